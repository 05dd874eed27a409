#pragma once
// wind.csv (docs/outputs.md, "wind"): the wind one UAV sees, one row per sample, written by
// `firetrack wind` through a CsvFileWriter (the record may be too long to hold in memory).

#include <string>
#include <vector>

#include "output/csv_file_writer.hpp"
#include "wind/wind_field.hpp"

namespace firetrack::output {

/// wind.csv's columns: t_s; the turbulence along the mean wind, across it (to its left) and
/// up; then the gusts, the mean wind and their total in the world frame (x east, y north, z up).
const std::vector<std::string>& WindColumns();

/// Appends the row of the sample at t_s.
void AddWindRow(CsvFileWriter& csv, double t_s, const wind::WindParts& parts);

}  // namespace firetrack::output
