#pragma once
// The two kinds of figure the reports draw, as gnuplot scripts: panels of maps (PNG images of
// nodal fields, made with libpng, placed on mm axes with a colour bar, the pre-crack and a
// title) and panels of curves read from CSV files. Layout and styling live here only.
#include "render/colour_map.hpp"

#include <string>
#include <vector>

namespace brittle {

struct MapPanel {
  std::string image;            // PNG file, relative to the figure's directory (top row = largest y)
  int width = 0, height = 0;    // pixels = nodes
  double x0 = 0, y0 = 0;        // centre of the lower-left pixel, mm (symmetric frame)
  double pixel = 1;             // node spacing, mm
  std::string title;            // run, case and time
  ColourScale scale;            // what the colours mean; the bar is drawn from the same map
  std::string colour_label;     // e.g. "damage D"
  bool colour_bar = true;
  double precrack_length = 0;   // mm from the left edge to the plate centre; 0: none drawn
};

// Draws the panels row by row, `columns` per row, into DIRECTORY/OUTPUT (PNG via pngcairo).
void draw_maps(const std::string& directory, const std::string& output, const std::vector<MapPanel>& panels,
               int columns);

struct CurveSeries {
  std::string title;            // legend entry
  std::string data;             // CSV file, relative to the figure's directory
  int x_column = 1, y_column = 2;  // 1-based, as gnuplot counts
  double x_scale = 1, y_scale = 1;  // plotted value = column * scale (e.g. s -> us)
  bool points = false;          // points instead of lines (e.g. the paper's table values)
  // A series of a family drawn alike (draws of one arithmetic): its line type (1-based; 0:
  // gnuplot's own, by order), and whether it has the family's legend entry.
  int line_type = 0;
  bool titled = true;
};

struct CurvePanel {
  std::string title, xlabel, ylabel;
  bool log_y = false;
  std::vector<CurveSeries> series;
  double y_min = 0, y_max = 0;  // y range; equal: gnuplot's automatic range
};

void draw_curves(const std::string& directory, const std::string& output, const std::vector<CurvePanel>& panels,
                 int columns);

// Points from a CSV file with columns run,x,y,colour,shape (a header row first); colour and
// shape are 0-based indices into the two legend lists.
struct ScatterPanel {
  std::string title, xlabel, ylabel;
  bool log_x = false, log_y = false;
  std::string data;                  // CSV file, relative to the figure's directory
  std::vector<std::string> colours;  // legend of the colours
  std::vector<std::string> shapes;   // legend of the shapes
};

void draw_scatter(const std::string& directory, const std::string& output, const ScatterPanel& panel);

// A table of coloured cells from a CSV file with columns row,column,category,mark (a header row
// first; 0-based indices, rows drawn top to bottom): the category sets the cell's colour, the
// mark (-1: none) a symbol in it. Both index their legend lists.
struct GridPanel {
  std::string title;
  std::vector<std::string> rows, columns;
  std::string data;                  // CSV file, relative to the figure's directory
  struct Category {
    std::string label, colour;       // colour as '#rrggbb'
  };
  std::vector<Category> categories;
  std::vector<std::string> marks;    // legend of the marks: filled circle, open circle, cross, ...
};

void draw_grid(const std::string& directory, const std::string& output, const GridPanel& panel);

}  // namespace brittle
