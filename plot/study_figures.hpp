#pragma once
// The figures of a finished sensitivity study (docs/design.md section 17), one per output, written
// beside report.md as PNG and SVG (plot/plot_canvas.hpp's SaveFigure, atomically):
//   morris_<output>: every parameter's mu_star (x, with its bootstrap interval) against its
//                    sigma (y), labelled; the dashed line sigma = mu_star (points above it
//                    act nonlinearly or through interactions) and the noise floor band.
//   sobol_<output>:  S1 and ST bars per parameter, most important first, with their
//                    bootstrap intervals and the noise floor of ST.
//   oat_<output>:    a panel per parameter (most important first, one y scale): the output
//                    against the parameter's value, the mean over replicates with a +-1
//                    replicate std band, the base value dotted.
// <output> is the output's name made file-safe (output::FileSafeName).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "output/study_output.hpp"

namespace firetrack::plot {

/// The file stem of output `output`'s figure: "<method>_<output>" ("morris_coverage_final").
std::string StudyFigureStem(const output::StudyOutcome& outcome, std::size_t output);

/// Renders output `output`'s figure of each method. Throw std::out_of_range for an output
/// without indices, core::RunError when a file cannot be rendered or written.
void RenderMorrisFigure(const output::StudyOutcome& outcome, std::size_t output, const std::filesystem::path& png_path,
                        const std::filesystem::path& svg_path);
void RenderSobolFigure(const output::StudyOutcome& outcome, std::size_t output, const std::filesystem::path& png_path,
                       const std::filesystem::path& svg_path);
void RenderOatFigure(const output::StudyOutcome& outcome, std::size_t output, const std::filesystem::path& png_path,
                     const std::filesystem::path& svg_path);

/// Renders every output's figure of the outcome's method into `dir` (which must exist) as
/// STEM.png and STEM.svg; returns the stems, one per output, in output order.
std::vector<std::string> RenderStudyFigures(const std::filesystem::path& dir, const output::StudyOutcome& outcome);

}  // namespace firetrack::plot
