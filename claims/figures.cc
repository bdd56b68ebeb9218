#include "claims/figures.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

namespace dpmsr {
namespace {

// The shell word for a path: single-quoted, quotes escaped.
std::string Quoted(const std::string& path) {
  std::string q = "'";
  for (char c : path) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string Script(const Figure& f) {
  const int n = f.scenario->num_agents();
  std::string plot;
  for (int i = 0; i < n; ++i) {
    const bool malicious = f.scenario->IsMalicious(i);
    plot += fmt::format("{}'{}.dat' using 1:{} with lines lw {} dt {} title 'agent {}{}'",
                        i == 0 ? "plot " : ", \\\n     ", f.name, i + 2, malicious ? 1 : 2,
                        malicious ? 2 : 1, i + 1, malicious ? " (malicious)" : "");
  }
  const std::string lo = FormatSignificant(f.safe.lo, 10), hi = FormatSignificant(f.safe.hi, 10);
  // The y range covers the trajectories and the safety interval, with a
  // margin, so that both dotted lines are always visible.
  Rational y_min = f.safe.lo, y_max = f.safe.hi;
  for (const std::vector<Rational>& row : *f.positions) {
    for (const Rational& x : row) {
      y_min = x < y_min ? x : y_min;
      y_max = x > y_max ? x : y_max;
    }
  }
  const Rational pad = (y_max - y_min) / 20;
  return fmt::format(
      "# {title}\n"
      "# Drawn from the exact trajectory in {name}.dat (t = kT, then x-hat_i[k] per agent).\n"
      "set terminal pngcairo size 780,440 font ',11'\n"
      "set output '{name}.png'\n"
      "set title \"{title}\" noenhanced\n"
      "set xlabel 'time t = kT'\n"
      "set ylabel 'position'\n"
      "set key outside bottom center horizontal noenhanced\n"
      "set yrange [{y_min}:{y_max}]\n"
      "set grid\n"
      "set arrow 1 from graph 0, first {lo} to graph 1, first {lo} nohead dt 3 lc rgb 'gray40'\n"
      "set arrow 2 from graph 0, first {hi} to graph 1, first {hi} nohead dt 3 lc rgb 'gray40'\n"
      "set label 1 '{safe}' at graph 0.99, first {hi} right offset 0,0.7 tc rgb 'gray40' "
      "noenhanced\n"
      "{plot}\n"
      "set terminal svg size 780,440 font 'sans,11'\n"
      "set output '{name}.svg'\n"
      "replot\n",
      fmt::arg("title", f.title), fmt::arg("name", f.name), fmt::arg("lo", lo), fmt::arg("hi", hi),
      fmt::arg("safe", f.safe_name), fmt::arg("plot", plot),
      fmt::arg("y_min", FormatSignificant(y_min - pad, 6)),
      fmt::arg("y_max", FormatSignificant(y_max + pad, 6)));
}

}  // namespace

std::vector<std::string> DrawFigure(const ClaimContext& context, const Figure& f) {
  std::string data = "# t";
  for (int i = 0; i < f.scenario->num_agents(); ++i) data += fmt::format(" x{}", i + 1);
  data += "\n";
  for (size_t k = 0; k < f.positions->size(); ++k) {
    data += FormatSignificant(f.scenario->T * Rational(static_cast<long>(k)), 10);
    for (const Rational& x : (*f.positions)[k]) data += " " + FormatSignificant(x, 10);
    data += "\n";
  }
  const std::string dat = context.Write("figures/" + f.name + ".dat", data);
  const std::string gp = context.Write("figures/" + f.name + ".gp", Script(f));
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
    throw std::runtime_error("gnuplot not found (Debian: apt-get install gnuplot-nox)");
  const std::string folder = (context.out() / "figures").string();
  const std::string command = fmt::format("cd {} && gnuplot {}.gp 2> {}.log", Quoted(folder),
                                          Quoted(f.name), Quoted(f.name));
  if (std::system(command.c_str()) != 0)
    throw std::runtime_error(
        fmt::format("gnuplot failed on {}/{}.gp (see {}.log)", folder, f.name, f.name));
  std::filesystem::remove(context.out() / "figures" / (f.name + ".log"));
  return {"figures/" + f.name + ".png", "figures/" + f.name + ".svg", dat, gp};
}

}  // namespace dpmsr
