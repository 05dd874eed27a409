#include "io/evolution_output.hpp"

#include <charconv>

#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"

namespace firetrack::io {

namespace {

std::string Shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string List(const std::array<double, core::kGainPairs>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ", ";
    out += Shortest(values[i]);
  }
  out += ']';
  return out;
}

// YAML double-quoted scalar.
std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch == '\n' ? ' ' : ch;
  }
  return out + "\"";
}

}  // namespace

std::string GainsYaml(const core::Gains& gains, const std::string& name, const std::string& description) {
  std::string out = "# Potential-field gains (c1..c10, e1..e10 in the paper's chromosome order), written by firetrack.\n";
  out += "name: ";
  out += Quoted(name);
  out += "\ndescription: ";
  out += Quoted(description);
  out += "\npotential_fields:\n  c: ";
  out += List(gains.c);
  out += "\n  e: ";
  out += List(gains.e);
  out += "\n";
  return out;
}

void WriteIndividualsCsv(const std::filesystem::path& path, const std::vector<Individual>& individuals) {
  std::vector<std::string> header = {"coverage", "energy_remaining"};
  for (const char* prefix : {"c", "e"}) {
    for (int i = 1; i <= core::kGainPairs; ++i) header.push_back(std::string(prefix).append(std::to_string(i)));
  }
  CsvWriter csv(std::move(header));
  for (const Individual& ind : individuals) {
    csv.Add(ind.coverage).Add(ind.energy_remaining);
    for (double c : ind.gains.c) csv.Add(c);
    for (double e : ind.gains.e) csv.Add(e);
    csv.EndRow();
  }
  csv.Save(path);
}

void WriteGenerationsCsv(const std::filesystem::path& path, const std::vector<GenerationRow>& rows) {
  CsvWriter csv({"generation", "evaluations", "hypervolume", "best_coverage", "best_energy", "wall_s"});
  for (const GenerationRow& r : rows) {
    csv.Add(r.generation).Add(r.evaluations).Add(r.hypervolume).Add(r.best_coverage).Add(r.best_energy)
        .Add(r.wall_s).EndRow();
  }
  csv.Save(path);
}

}  // namespace firetrack::io
