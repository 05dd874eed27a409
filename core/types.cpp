#include "core/types.hpp"

#include "core/param_table.hpp"

namespace firetrack::core {

const ParamTable<Aoi>& AoiParamTable() {
  static const ParamTable<Aoi> table = [] {
    ParamTable<Aoi> t("aoi");
    t.Real("size_x_m", &Aoi::size_x_m, "m", Closed(10, 1e5),
           "AOI extent along x (east); a multiple of `fire.cell_m`");
    t.Real("size_y_m", &Aoi::size_y_m, "m", Closed(10, 1e5),
           "AOI extent along y (north); a multiple of `fire.cell_m`");
    return t;
  }();
  return table;
}

}  // namespace firetrack::core
