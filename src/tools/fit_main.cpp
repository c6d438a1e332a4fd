// windloads-fit: indicial functions from measured flutter derivatives (see --help).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/args.hpp"
#include "windloads/config/deck_loader.hpp"
#include "windloads/config/search_path.hpp"
#include "config/flutter_csv.hpp"
#include "windloads/fit/indicial_fit.hpp"

using namespace windloads;
namespace fs = std::filesystem;

namespace {

const char* kUsage = R"(Usage: windloads-fit --derivatives FILE --width B --lift-slope CL --moment-slope CM [options]
       windloads-fit --derivatives-of DECK [--k LIST] --out FILE

Fits the four self-excited indicial functions Phi(s) = 1 - sum a_j exp(-b_j s) (a0 = 1, b_j >= 0)
to measured flutter derivatives H1*..H4*, A1*..A4* by nonlinear least squares on the residual of
the thesis' eq. 5.21 with the signs of MODEL.md (Levenberg-Marquardt from several starting
points), and writes a deck YAML fragment ready for config/decks/ (add static_coefficients).

Input CSV (example: config/flutter/akashi_equivalent.csv): a '# sign convention: Scanlan' line, a header
K,H1,H2,H3,H4,A1,A2,A3,A4 (or k,... for k = omega B / 2U), one row per frequency.

Options:
  --derivatives FILE    measured flutter derivatives (CSV; or a name in $WINDLOADS_CONFIG_PATH/flutter
                        or the shipped flutter/, e.g. akashi_equivalent)
  --width B             deck width [m]
  --lift-slope CL       C_L' [1/rad], Scanlan's convention (lift positive down: negative for a
                        deck whose upward lift grows with alpha)
  --moment-slope CM     C_M' [1/rad]
  --terms N|auto        exponential terms per function, 1..4, or auto: chosen per function by
                        Schwarz's information criterion (default auto)
  --max-rate B          a bounded fit: every decay rate b_j <= B (per unit s).  Derivatives measured
                        up to a high K, where apparent-mass terms grow like K and K^2, make the
                        unbounded fit use fast lags (b ~ 1e5, a ~ 1e8, Phi(0) ~ -1e8) that a run
                        from rest turns into enormous loads; a few times the largest measured k
                        keeps the functions well-conditioned
  --max-phi0 P          a bounded fit: |Phi(0)| = |1 - sum a_j| <= P (with or without --max-rate)
  --max-weight A        a bounded fit: every |a_j| <= A, so |Phi(0)| <= 1 + n A as well (not with
                        --max-phi0).  --max-rate or --max-phi0 alone may leave two large opposite
                        a_j with nearly equal b_j (a difference quotient for the derivative term)
  --name NAME           deck name in the fragment (default: the file's stem)
  --out FILE            where to write the fragment (default: standard output)
  --plots DIR           PNG plots: measured and fitted derivatives against K, like the thesis'
                        Figure 23, and the fitted functions against s, like its Figure 22
  --derivatives-of DECK write the equivalent flutter derivatives of a deck (a file or a deck
                        name) at --k (default 0.05..2, 16 log-spaced) to --out, and exit
  --help                this text

Prints, per derivative, the RMS residual of the fit, and per function its terms, Phi(0), largest
|a_j|, largest b_j and RMS |T - target|, flagging a function that loading the deck will warn
about (|Phi(0)| or |a_j| above 100).  With a bound it fits without it as well and prints what the
bound costs: both residuals side by side.  Exit status: 0, 1 failure, 2 bad input.
)";

const char* kNames[8] = {"H1", "H2", "H3", "H4", "A1", "A2", "A3", "A4"};

double value_of(const aero::FlutterDerivatives& fd, int i) { return i < 4 ? fd.H[static_cast<std::size_t>(i)] : fd.A[static_cast<std::size_t>(i - 4)]; }

std::string yaml_list(const aero::IndicialFunction& f, bool b) {
    std::ostringstream out;
    out.precision(10);
    out << '[';
    for (int j = 0; j < f.term_count(); ++j) out << (j ? ", " : "") << (b ? f.term(j).b : f.term(j).a);
    out << ']';
    return out.str();
}

int write_derivatives_of(const cli::Args& args) {
    const std::string deck_value = args.value("--derivatives-of");
    const auto deck = config::load_deck(deck_value);
    std::vector<double> ks;
    if (args.has("--k")) {
        ks = args.positives("--k", {});
    } else {
        for (int i = 0; i < 16; ++i) ks.push_back(0.05 * std::pow(40.0, i / 15.0));
    }
    std::vector<aero::FlutterDerivatives> rows;
    for (double k : ks) rows.push_back(aero::equivalent_flutter_derivatives(deck, k));
    config::write_flutter_csv(args.required("--out"), rows, "equivalent flutter derivatives of " + deck.name + " (deck " +
                                                              fs::path(deck_value).filename().string() + ")");
    return cli::kExitOk;
}

void write_plots(const fs::path& dir, const std::vector<aero::FlutterDerivatives>& measured, const fit::DeckFit& fitted,
                 double lift_slope, double moment_slope, const std::string& name) {
    fs::create_directories(dir);
    std::ofstream d(dir / "fit_derivatives.csv");
    d.precision(12);
    d << "kind,K,H1,H2,H3,H4,A1,A2,A3,A4\n";
    for (const auto& m : measured) {
        d << "measured," << 2.0 * m.reduced_frequency;
        for (int i = 0; i < 8; ++i) d << ',' << value_of(m, i);
        d << '\n';
    }
    const double lo = measured.front().reduced_frequency, hi = measured.back().reduced_frequency;
    for (int i = 0; i <= 200; ++i) {
        const double k = lo * std::pow(hi / lo, i / 200.0);
        const aero::SelfExcitedResponses t{fitted.lift_alpha.function.frequency_response(k),
                                           fitted.lift_heave.function.frequency_response(k),
                                           fitted.moment_alpha.function.frequency_response(k),
                                           fitted.moment_heave.function.frequency_response(k)};
        const auto fd = aero::flutter_derivatives(t, lift_slope, moment_slope, k);
        d << "fitted," << 2.0 * k;
        for (int j = 0; j < 8; ++j) d << ',' << value_of(fd, j);
        d << '\n';
    }
    std::ofstream f(dir / "fit_functions.csv");
    f << "s,lift_alpha,lift_heave,moment_alpha,moment_heave\n";
    for (int i = 0; i <= 400; ++i) {
        const double s = 0.1 * i;
        f << s << ',' << fitted.lift_alpha.function.value(s) << ',' << fitted.lift_heave.function.value(s) << ','
          << fitted.moment_alpha.function.value(s) << ',' << fitted.moment_heave.function.value(s) << '\n';
    }
    d.close();
    f.close();
    cli::run_plot_script("plot_fit.py", {dir.string(), name});
}

// The relative RMS residual of each derivative, fitted minus measured at the measured frequencies.
std::array<double, 8> derivative_residuals(const std::vector<aero::FlutterDerivatives>& measured, const fit::DeckFit& fitted,
                                           double lift_slope, double moment_slope, std::array<double, 8>* rms = nullptr,
                                           std::array<double, 8>* magnitude = nullptr) {
    std::array<double, 8> relative{};
    for (int i = 0; i < 8; ++i) {
        double res = 0.0, mag = 0.0;
        for (const auto& m : measured) {
            const double k = m.reduced_frequency;
            const aero::SelfExcitedResponses t{fitted.lift_alpha.function.frequency_response(k),
                                               fitted.lift_heave.function.frequency_response(k),
                                               fitted.moment_alpha.function.frequency_response(k),
                                               fitted.moment_heave.function.frequency_response(k)};
            const double e = value_of(aero::flutter_derivatives(t, lift_slope, moment_slope, k), i) - value_of(m, i);
            res += e * e;
            mag += value_of(m, i) * value_of(m, i);
        }
        const double n = static_cast<double>(measured.size());
        const auto u = static_cast<std::size_t>(i);
        if (rms) (*rms)[u] = std::sqrt(res / n);
        if (magnitude) (*magnitude)[u] = std::sqrt(mag / n);
        relative[u] = mag > 0 ? std::sqrt(res / mag) : 0.0;
    }
    return relative;
}

std::array<const fit::FunctionFit*, 4> functions_of(const fit::DeckFit& f) {
    return {&f.lift_alpha, &f.lift_heave, &f.moment_alpha, &f.moment_heave};
}

const char* const kFunctionKeys[4] = {"lift_alpha", "lift_heave", "moment_alpha", "moment_heave"};

double largest_rate(const aero::IndicialFunction& f) {
    double b = 0.0;
    for (int j = 0; j < f.term_count(); ++j) b = std::max(b, f.term(j).b);
    return b;
}

std::string bounds_text(const fit::FitBounds& bounds) {
    std::ostringstream out;
    out.precision(6);
    if (bounds.rate_bounded()) out << "b_j <= " << bounds.max_rate;
    if (bounds.rate_bounded() && bounds.phi0_bounded()) out << ", ";
    if (bounds.phi0_bounded()) out << "|Phi(0)| <= " << bounds.max_phi0;
    if (bounds.weight_bounded()) out << (bounds.rate_bounded() ? ", " : "") << "|a_j| <= " << bounds.max_weight;
    return out.str();
}

int run(int argc, char** argv) {
    const cli::Args args(argc, argv, kUsage,
                         {"--derivatives", "--width", "--lift-slope", "--moment-slope", "--terms", "--name", "--out",
                          "--plots", "--derivatives-of", "--k", "--max-rate", "--max-phi0", "--max-weight"},
                         {});
    if (args.has("--derivatives-of")) return write_derivatives_of(args);
    const std::string file = args.required("--derivatives");
    const double width = args.number("--width", 0.0);
    const double lift_slope = args.number("--lift-slope", 0.0);
    const double moment_slope = args.number("--moment-slope", 0.0);
    if (!(width > 0.0)) throw cli::UsageError("--width: the deck width B > 0 [m] is needed");
    if (lift_slope == 0.0 || moment_slope == 0.0) throw cli::UsageError("--lift-slope and --moment-slope are needed (non-zero)");
    int terms = 0;
    const std::string terms_text = args.value("--terms", "auto");
    if (terms_text != "auto") {
        terms = static_cast<int>(args.integer("--terms", 0));
        if (terms < 1 || terms > 4) throw cli::UsageError("--terms: expected 1..4 or auto");
    }
    fit::FitBounds bounds;
    if (args.has("--max-rate")) {
        bounds.max_rate = args.number("--max-rate", 0.0);
        if (!(bounds.max_rate > 0.0 && std::isfinite(bounds.max_rate))) throw cli::UsageError("--max-rate: expected a decay rate > 0 [1/s]");
    }
    if (args.has("--max-phi0")) {
        bounds.max_phi0 = args.number("--max-phi0", 0.0);
        if (!(bounds.max_phi0 > 0.0 && std::isfinite(bounds.max_phi0))) throw cli::UsageError("--max-phi0: expected a bound > 0 on |Phi(0)|");
    }
    if (args.has("--max-weight")) {
        bounds.max_weight = args.number("--max-weight", 0.0);
        if (!(bounds.max_weight > 0.0 && std::isfinite(bounds.max_weight))) throw cli::UsageError("--max-weight: expected a bound > 0 on |a_j|");
        if (bounds.phi0_bounded()) throw cli::UsageError("--max-weight and --max-phi0: give one of them (|a_j| < A bounds |Phi(0)| by 1 + n A)");
    }
    const auto measured = config::load_flutter_csv(config::find_config(config::ConfigKind::flutter, file).string());
    fit::DeckFit fitted, unbounded;
    try {
        fitted = fit::fit_deck(measured, lift_slope, moment_slope, terms, bounds);
        if (bounds.any()) unbounded = fit::fit_deck(measured, lift_slope, moment_slope, terms);
    } catch (const std::invalid_argument& e) {
        throw config::ConfigError(file + ": " + e.what());
    }
    const std::string name = args.value("--name", fs::path(file).stem().string());
    const auto chosen = functions_of(fitted);

    std::ostringstream yaml;
    yaml.precision(10);
    yaml << "# Fitted by windloads-fit from " << file << " (" << measured.size() << " frequencies, K = "
         << 2.0 * measured.front().reduced_frequency << " .. " << 2.0 * measured.back().reduced_frequency
         << ", terms: " << terms_text << (bounds.any() ? ", bounded: " + bounds_text(bounds) : std::string()) << ").\n"
         << "# RMS |T - target|: lift_alpha " << fitted.lift_alpha.rms << ", lift_heave " << fitted.lift_heave.rms
         << ", moment_alpha " << fitted.moment_alpha.rms << ", moment_heave " << fitted.moment_heave.rms << "\n"
         << "# Phi(0):";
    for (int i = 0; i < 4; ++i) yaml << (i ? ", " : " ") << kFunctionKeys[i] << ' ' << chosen[static_cast<std::size_t>(i)]->function.initial_value();
    yaml << "\n"
         << "# Add static_coefficients (README.md, Configs) to make this a deck file.\n"
         << "name: " << name << "\n"
         << "source: fitted by windloads-fit from " << fs::path(file).filename().string() << "\n"
         << "width: " << width << "\nlift_slope: " << lift_slope << "\nmoment_slope: " << moment_slope << "\n"
         << "indicial_functions:\n";
    for (int i = 0; i < 4; ++i) {
        const auto& f = chosen[static_cast<std::size_t>(i)]->function;
        yaml << "  " << kFunctionKeys[i] << ": {a: " << yaml_list(f, false) << ", b: " << yaml_list(f, true) << "}\n";
    }
    const std::string out = args.value("--out", "-");
    if (out == "-") {
        std::cout << yaml.str();
    } else {
        std::ofstream o(out);
        if (!o) throw std::runtime_error("cannot write " + out);
        o << yaml.str();
    }

    std::FILE* report = out == "-" ? stderr : stdout;
    std::array<double, 8> rms{}, magnitude{};
    const auto relative = derivative_residuals(measured, fitted, lift_slope, moment_slope, &rms, &magnitude);
    std::array<double, 8> relative_unbounded{};
    if (bounds.any()) relative_unbounded = derivative_residuals(measured, unbounded, lift_slope, moment_slope);
    std::fprintf(report, "%-4s %14s %14s %10s%s\n", "", "RMS residual", "RMS measured", "relative", bounds.any() ? "  unbounded" : "");
    for (std::size_t i = 0; i < 8; ++i) {
        std::fprintf(report, "%-4s %14.6g %14.6g %10.3g", kNames[i], rms[i], magnitude[i], relative[i]);
        if (bounds.any()) std::fprintf(report, " %10.3g", relative_unbounded[i]);
        std::fprintf(report, "\n");
    }
    // Per function: what a time-domain run will see (Phi(0): the response to an input step).
    std::fprintf(report, "%-13s %5s %12s %12s %12s %14s %10s\n", "function", "terms", "Phi(0)", "max |a_j|", "max b_j",
                 "RMS |T-target|", "max");
    bool warned = false;
    for (std::size_t i = 0; i < 4; ++i) {
        const auto& f = *chosen[i];
        std::fprintf(report, "%-13s %5d %12.4g %12.4g %12.4g %14.3g %10.3g%s\n", kFunctionKeys[i], f.terms,
                     f.function.initial_value(), f.function.largest_weight(), largest_rate(f.function), f.rms, f.max_abs,
                     aero::is_ill_conditioned(f.function) ? "  ill-conditioned" : "");
        warned = warned || aero::is_ill_conditioned(f.function);
    }
    if (warned) {
        std::fprintf(report,
                     "ill-conditioned: |Phi(0)| or a |a_j| above %g (loading the deck warns): fast lags standing in for\n"
                     "derivative terms?  A run that starts from rest multiplies its first input by Phi(0).  A bounded fit\n"
                     "(--max-weight A, --max-rate B: a few times the largest measured k = %g, --max-phi0 P) gives a\n"
                     "well-conditioned deck at the cost in fit error it prints.\n",
                     aero::kLargeInitialValue, measured.back().reduced_frequency);
    }
    if (bounds.any()) {
        std::fprintf(report, "bounded fit (%s): its cost in fit error, unbounded -> bounded\n", bounds_text(bounds).c_str());
        std::fprintf(report, "%-13s %28s %26s %26s\n", "function", "RMS |T-target|", "Phi(0)", "max |a_j|");
        const auto free = functions_of(unbounded);
        for (std::size_t i = 0; i < 4; ++i) {
            const auto& b = *chosen[i];
            const auto& u = *free[i];
            std::fprintf(report, "%-13s %12.3g -> %-12.3g %11.4g -> %-11.4g %11.4g -> %-11.4g\n", kFunctionKeys[i], u.rms, b.rms,
                         u.function.initial_value(), b.function.initial_value(), u.function.largest_weight(),
                         b.function.largest_weight());
        }
    }
    if (args.has("--plots")) write_plots(args.value("--plots"), measured, fitted, lift_slope, moment_slope, name);
    return cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
    return cli::run_main("windloads-fit", [&] { return run(argc, argv); });
}
