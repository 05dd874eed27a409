// firetrack.Study (docs/python.md, "Studies"): a study's SALib problem, its design, the outputs
// of any rows and firetrack's own analysis, over workflow::OpenStudy; and the whole study as
// `firetrack sensitivity` runs it.

#include <atomic>
#include <mutex>

#include "bindings/common.hpp"
#include "bindings/parts.hpp"
#include "core/error.hpp"
#include "workflow/commands.hpp"
#include "workflow/study.hpp"

namespace firetrack::python {

namespace {

using Matrix = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::vector<std::vector<double>> RowsOf(const py::object& x, const char* key, std::size_t columns) {
  Matrix a;
  try {
    a = Matrix::ensure(x);
  } catch (const py::error_already_set&) {
    a = {};
  }
  if (!a || a.ndim() != 2 || static_cast<std::size_t>(a.shape(1)) != columns) {
    ThrowInputError(key, "expected a 2-D array of numbers with " + std::to_string(columns) + " columns");
  }
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(a.shape(0)), std::vector<double>(columns));
  const auto v = a.unchecked<2>();
  for (py::ssize_t r = 0; r < a.shape(0); ++r) {
    for (py::ssize_t c = 0; c < a.shape(1); ++c) rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = v(r, c);
  }
  return rows;
}

py::array_t<double> MatrixOf(const std::vector<std::vector<double>>& rows, std::size_t columns) {
  py::array_t<double> out({rows.size(), columns});
  auto v = out.mutable_unchecked<2>();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < columns; ++c) v(static_cast<py::ssize_t>(r), static_cast<py::ssize_t>(c)) = rows[r][c];
  }
  return out;
}

py::array_t<double> Vector(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

py::dict IndicesOf(const output::StudyOutputIndices& i, config::StudyMethod method) {
  py::dict d;
  switch (method) {
    case config::StudyMethod::kMorris:
      d["mu"] = Vector(i.morris.mu);
      d["mu_star"] = Vector(i.morris.mu_star);
      d["sigma"] = Vector(i.morris.sigma);
      d["mu_star_conf"] = Vector(i.morris.mu_star_conf);
      break;
    case config::StudyMethod::kSobol:
      d["S1"] = Vector(i.sobol.s1);
      d["S1_conf"] = Vector(i.sobol.s1_conf);
      d["ST"] = Vector(i.sobol.st);
      d["ST_conf"] = Vector(i.sobol.st_conf);
      break;
    case config::StudyMethod::kOat:
      d["low"] = Vector(i.oat.low);
      d["high"] = Vector(i.oat.high);
      d["range"] = Vector(i.oat.range);
      break;
  }
  d["noise_floor"] = i.noise_floor;
  d["below_noise"] = std::vector<bool>(i.below_noise.begin(), i.below_noise.end());
  return d;
}

class PyStudy {
 public:
  explicit PyStudy(const workflow::SensitivityRequest& request)
      : study_(std::make_unique<workflow::OpenStudy>(workflow::ReadStudyRequest(request))), request_(request) {}

  std::string ProblemJson() const { return study_->ProblemJson(); }
  py::array_t<double> Sample() const {
    const Eigen::MatrixXd& x = study_->design().physical;
    py::array_t<double> out({x.rows(), x.cols()});
    auto v = out.mutable_unchecked<2>();
    for (Eigen::Index r = 0; r < x.rows(); ++r) {
      for (Eigen::Index c = 0; c < x.cols(); ++c) v(r, c) = x(r, c);
    }
    return out;
  }

  py::tuple Evaluate(const py::object& x, unsigned threads, const py::object& progress) const {
    std::vector<std::vector<double>> rows = RowsOf(x, "X", study_->config().parameters.size());
    const std::size_t total = rows.size();
    std::atomic<bool> stop{false};
    std::atomic<std::size_t> done{0};
    std::vector<sim::PointOutputs> points;
    RunReleased([&] { points = study_->Evaluate(std::move(rows), threads, [&](std::size_t d, std::size_t) { done = d; }, &stop); },
                stop, ProgressTick(progress, done, total));
    std::vector<std::vector<double>> mean, sd;
    for (const sim::PointOutputs& p : points) {
      mean.push_back(p.mean);
      sd.push_back(p.std);
    }
    const std::size_t n = study_->outputs().size();
    return py::make_tuple(MatrixOf(mean, n), MatrixOf(sd, n));
  }

  py::dict Analyze(const py::object& y, const py::object& y_std) const {
    const std::size_t n = study_->outputs().size();
    const std::vector<std::vector<double>> mean = RowsOf(y, "Y", n);
    const std::vector<std::vector<double>> sd = y_std.is_none() ? std::vector<std::vector<double>>{} : RowsOf(y_std, "Y_std", n);
    py::dict out;
    for (const output::StudyOutputIndices& i : study_->Analyze(mean, sd)) out[py::str(i.output)] = IndicesOf(i, study_->config().method);
    return out;
  }

  py::list Run(const std::string& out, unsigned threads, bool resume, const py::object& say) const {
    workflow::SensitivityRequest r = request_;
    r.out = out;
    r.threads = threads;
    r.resume = resume;
    std::atomic<bool> stop{false};
    std::vector<std::string> lines;
    std::mutex lines_mutex;
    workflow::Written written;
    RunReleased([&] {
      written = workflow::Sensitivity(r, [&](const std::string& line) {
        const std::lock_guard lock(lines_mutex);
        lines.push_back(line);
      }, &stop);
    }, stop, [&] {
      std::vector<std::string> batch;
      {
        const std::lock_guard lock(lines_mutex);
        batch.swap(lines);
      }
      if (!say.is_none()) {
        for (const std::string& line : batch) say(line);
      }
    });
    py::list files;
    for (const auto& f : written.files) files.append(f.string());
    return files;
  }

  const workflow::OpenStudy& study() const { return *study_; }

 private:
  std::unique_ptr<workflow::OpenStudy> study_;
  workflow::SensitivityRequest request_;
};

}  // namespace

void BindStudies(py::module_& m) {
  py::class_<PyStudy>(m, "_Study")
      .def(py::init([](const std::string& study, int trajectories, int base_samples, int points, int steps, int replicates) {
             workflow::SensitivityRequest r;
             r.study = study;
             r.trajectories = trajectories;
             r.base_samples = base_samples;
             r.points = points;
             r.steps = steps;
             r.replicates = replicates;
             for (const auto& [key, value] : {std::pair{"trajectories", trajectories}, std::pair{"base_samples", base_samples},
                                              std::pair{"points", points}, std::pair{"steps", steps},
                                              std::pair{"replicates", replicates}}) {
               if (value < 0) ThrowInputError(key, "expected > 0, or 0 for the study file's own");
             }
             return std::make_unique<PyStudy>(r);
           }),
           py::arg("study"), py::arg("trajectories") = 0, py::arg("base_samples") = 0, py::arg("points") = 0,
           py::arg("steps") = 0, py::arg("replicates") = 0)
      .def("_problem_json", &PyStudy::ProblemJson)
      .def("_sample", &PyStudy::Sample)
      .def("_evaluate", &PyStudy::Evaluate, py::arg("X"), py::arg("threads") = 0, py::arg("progress") = py::none())
      .def("_analyze", &PyStudy::Analyze, py::arg("Y"), py::arg("Y_std") = py::none())
      .def("_run", &PyStudy::Run, py::arg("out"), py::arg("threads") = 0, py::arg("resume") = false,
           py::arg("say") = py::none())
      .def_property_readonly("outputs", [](const PyStudy& s) { return s.study().outputs(); })
      .def_property_readonly("parameters", [](const PyStudy& s) {
        std::vector<std::string> names;
        for (const config::StudyParameter& p : s.study().config().parameters) names.push_back(p.factor.name);
        return names;
      })
      .def_property_readonly("method", [](const PyStudy& s) { return std::string(config::StudyMethodName(s.study().config().method)); })
      .def_property_readonly("name", [](const PyStudy& s) { return s.study().config().name; });
}

}  // namespace firetrack::python
