#pragma once
// A study's figures, drawn from its finished runs into the study's report directory:
// DIR/NAME.png (+ NAME.gp, the gnuplot script) with its data beside it (NAME.csv, or
// maps/RUN-FIELD-TIMEus.png, the raw maps at one pixel per node, made with libpng).
#include "render/colour_map.hpp"
#include "study/run_outputs.hpp"
#include "study/study_file.hpp"

#include <map>
#include <string>
#include <vector>

namespace brittle {

struct RenderedFigure {
  std::string name;
  std::string image;               // relative to the study's report directory
  std::vector<std::string> data;   // CSV and raw map files, relative to the same
  std::string caption;             // what is drawn, including the colour scale
};

using RunSet = std::map<std::string, RunOutputs>;

// Draws `figure` into `directory` (created if needed). Throws RunFailure if drawing fails.
RenderedFigure draw_figure(const Study& study, const StudyFigure& figure, const RunSet& runs, const std::string& directory);

// The value of a function figure at x (for claims on Fig. 6).
double function_value(const StudyFigure& figure, double x);

// The colour scales of the maps, fixed for every map of a field (stated in the colour bars).
ColourScale damage_scale();
// Log scale from a tenth of the far-field static energy density sigma^2 / (2E) to the energy
// density of a homogeneous stretch at s0, 1.5 E s0^2 (eq. 7 with eq. 8): from the plate's
// background to where bonds break.
ColourScale energy_scale(const RunOutputs& run);

}  // namespace brittle
