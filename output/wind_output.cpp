#include "output/wind_output.hpp"

namespace firetrack::output {

const std::vector<std::string>& WindColumns() {
  static const std::vector<std::string> columns{
      "t_s",        "turb_u_mps", "turb_v_mps", "turb_w_mps", "gust_x_mps",  "gust_y_mps",  "gust_z_mps",
      "mean_x_mps", "mean_y_mps", "mean_z_mps", "total_x_mps", "total_y_mps", "total_z_mps"};
  return columns;
}

void AddWindRow(CsvFileWriter& csv, double t_s, const wind::WindParts& w) {
  csv.AddRow({t_s, w.turbulence_uvw.x(), w.turbulence_uvw.y(), w.turbulence_uvw.z(), w.gust_W.x(), w.gust_W.y(),
              w.gust_W.z(), w.mean_W.x(), w.mean_W.y(), w.mean_W.z(), w.total_W.x(), w.total_W.y(), w.total_W.z()});
}

}  // namespace firetrack::output
