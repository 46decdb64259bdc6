#include "daemon/console/grid_command.hpp"

namespace handgrid::daemon {

std::string render_top_view(const GridTopView& view) {
  if (view.columns == 0 || view.rows == 0) return "grid: no frame pair tracked yet\n";
  static constexpr char kShades[] = " .:-=+*#%@";
  constexpr int kSteps = sizeof(kShades) - 2;  // index of '@'
  const std::string border = "+" + std::string(view.columns, '-') + "+\n";
  std::string out = "top view, max likelihood over z (' ' none .. '@' 1); far side up\n" + border;
  for (int row = view.rows - 1; row >= 0; --row) {
    out += '|';
    for (int column = 0; column < view.columns; ++column) {
      // Rounded to the nearest shade; any likelihood at all shows at least '.'.
      const int level = view.level[row][column];
      int shade = (level * kSteps + 127) / 255;
      if (level > 0 && shade == 0) shade = 1;
      out += kShades[shade];
    }
    out += "|\n";
  }
  return out + border + " worker's side; x ->\n";
}

}  // namespace handgrid::daemon
