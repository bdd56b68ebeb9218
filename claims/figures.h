// The figures of Section `sect: simulations`, drawn by gnuplot (Debian's
// gnuplot-nox) from an exact trajectory: positions against time t = kT for
// every agent, the malicious ones dashed, the safety interval dotted, in
// the paper's 78 x 40 mm layout (780 x 440 pixels with the key below), as PNG and SVG. The
// data and the gnuplot script are written beside the images, so a figure
// is redrawn with `gnuplot NAME.gp` in its folder.
#ifndef DPMSR_CLAIMS_FIGURES_H_
#define DPMSR_CLAIMS_FIGURES_H_

#include <string>
#include <vector>

#include "claims/checks.h"
#include "model/rational.h"
#include "model/scenario.h"
#include "reference/safety_interval.h"

namespace dpmsr {

struct Figure {
  std::string name;   // file stem, e.g. "fig-syncposrobust"
  std::string title;  // the paper's caption
  const Scenario* scenario = nullptr;
  // x-hat_i[k] for k = 0..K (outer) and every agent (inner), exact.
  const std::vector<std::vector<Rational>>* positions = nullptr;
  Interval safe;          // drawn dotted
  std::string safe_name;  // "S" or "S_tau"
};

// Writes figures/NAME.dat and figures/NAME.gp under the context's folder
// and runs gnuplot on them; returns the files written (the .png and .svg
// first). std::runtime_error when gnuplot is missing or fails.
std::vector<std::string> DrawFigure(const ClaimContext& context, const Figure& figure);

}  // namespace dpmsr

#endif  // DPMSR_CLAIMS_FIGURES_H_
