#include "config/flutter_csv.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "config/yaml_reader.hpp"

namespace windloads::config {

namespace {
std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r");
    const auto b = s.find_last_not_of(" \t\r");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> cells_of(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(trim(c));
    return cells;
}
}  // namespace

std::vector<aero::FlutterDerivatives> load_flutter_csv(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw ConfigError(path + ": cannot open the flutter derivative file");
    auto where = [&](int line) { return path + ":" + std::to_string(line) + ": "; };
    std::string line;
    int number = 0;
    bool convention = false, header = false, in_terms_of_K = true;
    std::vector<int> column_of;  // file column -> 0: frequency, 1..4: H1..H4, 5..8: A1..A4
    std::vector<aero::FlutterDerivatives> rows;
    std::vector<std::string> names;
    while (std::getline(in, line)) {
        ++number;
        const std::string text = trim(line);
        if (text.empty()) continue;
        if (text[0] == '#') {
            const auto at = lower(text).find("sign convention:");
            if (at != std::string::npos) {
                if (lower(text).find("scanlan", at) == std::string::npos) {
                    throw ConfigError(where(number) + "only Scanlan's sign convention is read (lift positive down, h "
                                                      "positive down, alpha nose-up); convert the file first");
                }
                convention = true;
            }
            continue;
        }
        if (!header) {
            if (!convention) {
                throw ConfigError(where(number) + "state the sign convention before the header: a line "
                                                  "'# sign convention: Scanlan'");
            }
            names = cells_of(text);
            if (names.empty() || (names[0] != "K" && names[0] != "k")) {
                throw ConfigError(where(number) + "the first column must be K (= B omega / U) or k (= omega B / 2U), got '" +
                                  (names.empty() ? "" : names[0]) + "'");
            }
            in_terms_of_K = names[0] == "K";
            column_of.assign(names.size(), -1);
            column_of[0] = 0;
            for (std::size_t c = 1; c < names.size(); ++c) {
                std::string n = names[c];
                if (!n.empty() && n.back() == '*') n.pop_back();
                if (n.size() == 2 && (n[0] == 'H' || n[0] == 'A') && n[1] >= '1' && n[1] <= '4') {
                    column_of[c] = (n[0] == 'H' ? 1 : 5) + (n[1] - '1');
                } else {
                    throw ConfigError(where(number) + "column " + std::to_string(c + 1) + ": unknown column '" + names[c] +
                                      "' (expected H1..H4, A1..A4)");
                }
            }
            for (int want = 1; want <= 8; ++want) {
                const auto count = std::count(column_of.begin(), column_of.end(), want);
                const std::string name = std::string(want <= 4 ? "H" : "A") + std::to_string(want <= 4 ? want : want - 4);
                if (count != 1) {
                    throw ConfigError(where(number) + "column " + name + (count ? " appears twice" : " is missing"));
                }
            }
            header = true;
            continue;
        }
        const auto cells = cells_of(text);
        if (cells.size() != names.size()) {
            throw ConfigError(where(number) + "expected " + std::to_string(names.size()) + " values, got " +
                              std::to_string(cells.size()));
        }
        aero::FlutterDerivatives fd;
        for (std::size_t c = 0; c < cells.size(); ++c) {
            char* end = nullptr;
            const double v = std::strtod(cells[c].c_str(), &end);
            if (cells[c].empty() || *end != '\0' || !std::isfinite(v)) {
                throw ConfigError(where(number) + "column " + names[c] + ": '" + cells[c] + "' is not a finite number");
            }
            const int slot = column_of[c];
            if (slot == 0) {
                if (!(v > 0.0)) throw ConfigError(where(number) + "column " + names[c] + ": the frequency must be > 0");
                fd.reduced_frequency = in_terms_of_K ? v / 2.0 : v;
            } else if (slot <= 4) {
                fd.H[static_cast<std::size_t>(slot - 1)] = v;
            } else {
                fd.A[static_cast<std::size_t>(slot - 5)] = v;
            }
        }
        if (!rows.empty() && !(fd.reduced_frequency > rows.back().reduced_frequency)) {
            throw ConfigError(where(number) + "column " + names[0] + ": frequencies must increase from row to row");
        }
        rows.push_back(fd);
    }
    if (!header) throw ConfigError(path + ": no header line (K,H1,H2,H3,H4,A1,A2,A3,A4)");
    if (rows.empty()) throw ConfigError(path + ": no data rows");
    return rows;
}

void write_flutter_csv(const std::string& path, const std::vector<aero::FlutterDerivatives>& rows,
                       const std::string& comment) {
    std::ofstream out(path);
    if (!out) throw ConfigError(path + ": cannot write");
    out << "# " << comment << "\n# sign convention: Scanlan (lift positive down, h positive down, alpha nose-up)\n"
        << "K,H1,H2,H3,H4,A1,A2,A3,A4\n";
    out.precision(17);
    for (const auto& r : rows) {
        out << 2.0 * r.reduced_frequency;
        for (double h : r.H) out << ',' << h;
        for (double a : r.A) out << ',' << a;
        out << '\n';
    }
}

}  // namespace windloads::config
