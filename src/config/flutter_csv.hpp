// Flutter derivatives measured in a wind tunnel, as CSV:
//
//     # sign convention: Scanlan (lift positive down, h positive down, alpha nose-up)
//     K,H1,H2,H3,H4,A1,A2,A3,A4
//     0.4,-0.61,-0.05,0.21,0.12,-0.08,0.01,0.05,0.01
//
// The first column is K = B omega / U or k = omega B / (2U) (its header says which); the eight
// derivative columns come in any order, '*' after a name allowed.  The sign convention line is
// required: only Scanlan's (MODEL.md) is read, so a file in another one is not silently misread.
#pragma once

#include <string>
#include <vector>

#include "windloads/aero/flutter_derivatives.hpp"

namespace windloads::config {

// Throws ConfigError naming the file, the line and the column.
std::vector<aero::FlutterDerivatives> load_flutter_csv(const std::string& path);

// Writes derivatives in the same format (column K), 17 significant digits.
void write_flutter_csv(const std::string& path, const std::vector<aero::FlutterDerivatives>& rows,
                       const std::string& comment);

}  // namespace windloads::config
