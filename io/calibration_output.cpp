#include "io/calibration_output.hpp"

#include <nlohmann/json.hpp>

namespace firetrack::io {
namespace {

nlohmann::ordered_json Vec(const core::Vec3& v) { return nlohmann::ordered_json::array({v.x(), v.y(), v.z()}); }

}  // namespace

std::string CalibrationJson(const CalibrationRecord& r) {
  nlohmann::ordered_json j;
  j["airframe_in"] = r.airframe_in;
  j["airframe_out"] = r.airframe_out;
  j["physics_hz"] = r.physics_hz;
  j["settle_s"] = r.settle_s;
  j["window_s"] = r.window_s;
  j["tolerance"] = r.tolerance;
  nlohmann::ordered_json targets, achieved, residuals, model;
  nlohmann::ordered_json regimes = nlohmann::ordered_json::array();
  for (const CalibrationRegimeRecord& g : r.regimes) {
    targets[g.name] = g.target_w;
    achieved[g.name] = g.achieved_w;
    residuals[g.name] = g.residual;
    model[g.name] = g.model_w;
    regimes.push_back({{"name", g.name},
                       {"setpoint_mps", Vec(g.setpoint_mps)},
                       {"target_w", g.target_w},
                       {"achieved_w", g.achieved_w},
                       {"residual", g.residual},
                       {"model_w", g.model_w},
                       {"mean_velocity_mps", Vec(g.mean_velocity_mps)},
                       {"mean_tilt_deg", g.mean_tilt_deg},
                       {"mean_rotor_speed_rad_s", g.mean_rotor_speed_rad_s}});
  }
  j["targets_w"] = targets;
  j["achieved_w"] = achieved;
  j["residuals"] = residuals;
  j["model_w"] = model;
  j["regimes"] = regimes;
  nlohmann::ordered_json parameters = nlohmann::ordered_json::array();
  nlohmann::ordered_json fitted = nlohmann::ordered_json::object();
  for (const CalibrationParameterRecord& p : r.parameters) {
    parameters.push_back(
        {{"name", p.name}, {"key", p.key}, {"before", p.before}, {"model_fit", p.model_fit}, {"after", p.after}});
    fitted[p.name] = p.after;
  }
  j["parameters"] = parameters;
  j["fitted"] = fitted;
  j["model_iterations"] = r.model_iterations;
  j["iterations"] = r.iterations;
  j["flights"] = r.flights;
  j["wall_time_s"] = r.wall_time_s;
  return j.dump(2) + "\n";
}

}  // namespace firetrack::io
