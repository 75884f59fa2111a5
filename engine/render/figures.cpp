#include "render/figures.hpp"

#include "render/gnuplot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace brittle {
namespace {

// Number formatting that is the same on every machine (no locale): %.10g.
std::string num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

// Shared look: a readable sans font, UTF-8 (for µ and σ), no timestamps anywhere.
void preamble(std::ostringstream& gp, int width, int height) {
  gp << "set encoding utf8\n"
     << "set terminal pngcairo size " << width << "," << height << " font 'DejaVu Sans,11' noenhanced\n"
     << "set output brittle_output\n"
     << "set datafile separator ','\n";
  // Okabe-Ito colours: distinguishable with colour-blindness and in grey print; past seven lines
  // the same colours dashed (a figure of the conventions or the audit has up to 14), then again.
  const char* colours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"};
  for (int k = 0; k < 14; ++k)
    gp << "set linetype " << k + 1 << " lc rgb '" << colours[k % 7] << "' lw 2" << (k < 7 ? "" : " dt 2") << "\n";
  gp << "set linetype cycle 14\n";
}

}  // namespace

void draw_maps(const std::string& directory, const std::string& output, const std::vector<MapPanel>& panels,
               int columns) {
  columns = std::max(1, std::min(columns, int(panels.size())));
  const int rows = int((panels.size() + columns - 1) / columns);
  // At least one screen pixel per node, so that a crack a few nodes wide stays visible.
  int widest = 0;
  double aspect = 0;
  for (const auto& p : panels) {
    widest = std::max(widest, p.width);
    aspect = std::max(aspect, double(p.height) / double(p.width));
  }
  const int plot_width = std::max(560, widest);
  const int panel_width = plot_width + 190;  // tick labels left, colour bar right
  const int panel_height = int(std::lround(plot_width * aspect)) + 110;  // title above, axis label below
  std::ostringstream gp;
  preamble(gp, panel_width * columns, panel_height * rows);
  gp << "set multiplot layout " << rows << "," << columns << "\n"
     << "set size ratio -1\n"
     << "set xlabel 'x (mm)'\nset ylabel 'y (mm)'\n"
     << "set tics out nomirror\n"
     << "set colorbox vertical\n";
  for (const auto& p : panels) {
    const double x1 = p.x0 + (p.width - 1) * p.pixel, y1 = p.y0 + (p.height - 1) * p.pixel;
    gp << "\n# " << p.title << "\n"
       << "set title " << gp_quote(p.title) << "\n"
       << "set xrange [" << num(p.x0 - 0.5 * p.pixel) << ":" << num(x1 + 0.5 * p.pixel) << "]\n"
       << "set yrange [" << num(p.y0 - 0.5 * p.pixel) << ":" << num(y1 + 0.5 * p.pixel) << "]\n"
       << p.scale.map->gnuplot_palette() << "\n"
       << (p.scale.logarithmic ? "set logscale cb\nset format cb '1e%T'\n" : "unset logscale cb\nset format cb '%g'\n")
       << "set cbrange [" << num(p.scale.lo) << ":" << num(p.scale.hi) << "]\n"
       << "set cblabel " << gp_quote(p.colour_label) << "\n"
       << (p.colour_bar ? "set colorbox\n" : "unset colorbox\n")
       << "unset arrow\n";
    if (p.precrack_length > 0)
      gp << "set arrow 1 from " << num(p.x0 - 0.5 * p.pixel) << ",0 to " << num(p.x0 - 0.5 * p.pixel + p.precrack_length)
         << ",0 nohead front lc rgb '#000000' lw 2\n";
    // The image carries the colours; the invisible NaN point makes gnuplot draw the palette's bar.
    gp << "plot " << gp_quote(p.image) << " binary filetype=png flipy dx=" << num(p.pixel) << " dy=" << num(p.pixel)
       << " origin=(" << num(p.x0) << "," << num(p.y0) << ") with rgbimage notitle, NaN with points palette notitle\n";
  }
  gp << "unset multiplot\n";
  run_gnuplot(gp.str(), directory, output);
}

void draw_curves(const std::string& directory, const std::string& output, const std::vector<CurvePanel>& panels,
                 int columns) {
  columns = std::max(1, std::min(columns, int(panels.size())));
  const int rows = int((panels.size() + columns - 1) / columns);
  std::ostringstream gp;
  preamble(gp, 760 * columns, 500 * rows);
  gp << "set multiplot layout " << rows << "," << columns << "\n"
     << "set grid lc rgb '#dddddd'\nset key below maxrows 3\nset tics out nomirror\n";
  for (const auto& p : panels) {
    gp << "\nset title " << gp_quote(p.title) << "\n"
       << "set xlabel " << gp_quote(p.xlabel) << "\nset ylabel " << gp_quote(p.ylabel) << "\n"
       << (p.log_y ? "set logscale y\nset format y '1e%T'\n" : "unset logscale y\nset format y '%g'\n");
    if (p.y_min < p.y_max) gp << "set yrange [" << num(p.y_min) << ":" << num(p.y_max) << "]\n";
    else gp << "set yrange [*:*]\n";
    gp << "plot ";
    for (size_t k = 0; k < p.series.size(); ++k) {
      const auto& s = p.series[k];
      gp << (k ? ", \\\n     " : "") << gp_quote(s.data) << " using ($" << s.x_column << "*" << num(s.x_scale) << "):($"
         << s.y_column << "*" << num(s.y_scale) << ") skip 1 "
         << (s.points ? "with points pt 7 ps 1.5" : "with lines")
         << (s.line_type > 0 ? " lt " + std::to_string(s.line_type) : std::string())
         << (s.titled ? " title " + gp_quote(s.title) : std::string(" notitle"));
    }
    if (p.series.empty()) gp << "NaN notitle";
    gp << "\n";
  }
  gp << "unset multiplot\n";
  run_gnuplot(gp.str(), directory, output);
}

void draw_scatter(const std::string& directory, const std::string& output, const ScatterPanel& p) {
  std::ostringstream gp;
  preamble(gp, 1100, 800);
  gp << "set grid lc rgb '#dddddd'\nset tics out nomirror\nset key outside right top vertical\n"
     << "set offsets graph 0.05, graph 0.05, graph 0.08, graph 0.08\n"
     << "set title " << gp_quote(p.title) << "\n"
     << "set xlabel " << gp_quote(p.xlabel) << "\nset ylabel " << gp_quote(p.ylabel) << "\n"
     << (p.log_x ? "set logscale x\nset format x '1e%T'\n" : "set format x '%g'\n")
     << (p.log_y ? "set logscale y\nset format y '%g'\n" : "set format y '%g'\n");
  const int shapes[] = {7, 5, 9, 11, 13, 15, 4, 6};  // filled circle, square, triangles, diamond, pentagon, open ones
  // Past the seven Okabe-Ito line colours, seven more of Carto's "Bold" set, so that an audit's
  // dozen arithmetics keep a colour each (the lines' dashed repeats do not help points).
  const char* more_colours[] = {"#7F3C8D", "#11A579", "#F2B701", "#E73F74", "#3969AC", "#80BA5A", "#A5AA99"};
  auto colour_of = [&](size_t c) {
    return c < 7 ? "lt " + std::to_string(c + 1) : "lc rgb '" + std::string(more_colours[(c - 7) % 7]) + "'";
  };
  gp << "plot ";
  bool first = true;
  // One clause per (colour, shape) pair, titled only once per colour; then the shapes' legend.
  for (size_t c = 0; c < p.colours.size(); ++c)
    for (size_t k = 0; k < p.shapes.size(); ++k) {
      gp << (first ? "" : ", \\\n     ") << gp_quote(p.data) << " using 2:(($4 == " << c << " && $5 == " << k
         << ") ? $3 : NaN) skip 1 with points pt " << shapes[k % 8] << " ps 1.6 " << colour_of(c) << " "
         << (k == 0 ? "title " + gp_quote(p.colours[c]) : std::string("notitle"));
      first = false;
    }
  for (size_t k = 0; k < p.shapes.size(); ++k)
    gp << (first ? "" : ", \\\n     ") << "NaN with points pt " << shapes[k % 8] << " ps 1.6 lc rgb '#555555' title "
       << gp_quote(p.shapes[k]), first = false;
  if (first) gp << "NaN notitle";
  gp << "\n";
  run_gnuplot(gp.str(), directory, output);
}

void draw_grid(const std::string& directory, const std::string& output, const GridPanel& p) {
  size_t widest_row = 0;
  for (const auto& r : p.rows) widest_row = std::max(widest_row, r.size());
  const int width = 260 + int(widest_row) * 7 + 120 * int(std::max<size_t>(1, p.columns.size()));
  const int height = 260 + 22 * int(std::max<size_t>(1, p.rows.size()));
  std::ostringstream gp;
  preamble(gp, width, height);
  gp << "set title " << gp_quote(p.title) << "\n"
     << "set key below horizontal\nset tics nomirror scale 0\nunset border\n"
     << "set xrange [-0.5:" << num(double(p.columns.size()) - 0.5) << "]\n"
     << "set yrange [" << num(double(p.rows.size()) - 0.5) << ":-0.5]\n";  // first row on top
  gp << "set xtics rotate by 30 right (";
  for (size_t k = 0; k < p.columns.size(); ++k) gp << (k ? ", " : "") << gp_quote(p.columns[k]) << " " << k;
  gp << ")\nset ytics (";
  for (size_t k = 0; k < p.rows.size(); ++k) gp << (k ? ", " : "") << gp_quote(p.rows[k]) << " " << k;
  gp << ")\n";
  const int shapes[] = {7, 6, 2, 1, 5, 4};  // filled circle, open circle, cross, plus, squares
  gp << "plot ";
  bool first = true;
  for (size_t c = 0; c < p.categories.size(); ++c) {
    gp << (first ? "" : ", \\\n     ") << gp_quote(p.data) << " using 2:(($3 == " << c
       << ") ? $1 : NaN):(0.47):(0.47) skip 1 with boxxyerror fs solid 1.0 noborder fc rgb " << gp_quote(p.categories[c].colour)
       << " title " << gp_quote(p.categories[c].label);
    first = false;
  }
  for (size_t m = 0; m < p.marks.size(); ++m) {
    gp << (first ? "" : ", \\\n     ") << gp_quote(p.data) << " using 2:(($4 == " << m << ") ? $1 : NaN) skip 1 with points pt "
       << shapes[m % 6] << " ps 1.3 lc rgb '#000000' title " << gp_quote(p.marks[m]);
    first = false;
  }
  if (first) gp << "NaN notitle";
  gp << "\n";
  run_gnuplot(gp.str(), directory, output);
}

}  // namespace brittle
