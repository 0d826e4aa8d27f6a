#include "plants/bullet/bullet_frames.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/atomic_file.hpp"

namespace handover {
namespace {

using nlohmann::json;

constexpr double kSameTime_s = 1e-9;
constexpr const char* kArmNames[] = {"wam1", "wam2"};

json vector_json(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

std::string_view kind_name(SceneBox::Kind kind) {
  switch (kind) {
    case SceneBox::Kind::pad:
      return "pad";
    case SceneBox::Kind::object:
      return "object";
    case SceneBox::Kind::support:
      return "support";
  }
  return "unknown";
}

json box_json(const SceneBox& box) {
  const Eigen::Quaterniond q(box.pose.linear());
  json out = {{"kind", kind_name(box.kind)},
              {"half_extents_m", vector_json(box.half_extents_m)},
              {"position_m", vector_json(box.pose.translation())},
              {"orientation_wxyz", json::array({q.w(), q.x(), q.y(), q.z()})}};
  if (box.hand >= 0) out["hand"] = kArmNames[box.hand];
  return out;
}

json frame_json(const BulletView& view, const TraceSample& sample) {
  json boxes = json::array();
  for (const SceneBox& box : view.boxes) boxes.push_back(box_json(box));
  json arms = json::object();
  for (int arm = 0; arm < 2; ++arm) {
    json chain = json::array();
    for (const Eigen::Vector3d& point : view.arm_chains_m[arm]) chain.push_back(vector_json(point));
    arms[kArmNames[arm]] = chain;
  }
  return {{"time_s", view.time_s},
          {"mode", to_string(view.mode)},
          {"command", sample.command ? json(to_string(*sample.command)) : json(nullptr)},
          {"boxes", boxes},
          {"arms", arms}};
}

}  // namespace

void write_bullet_frames(const std::vector<BulletView>& views, const Trace& trace,
                         const std::string& path) {
  if (views.size() != trace.samples.size())
    throw std::invalid_argument("frames: " + std::to_string(views.size()) + " views for " +
                                std::to_string(trace.samples.size()) + " trace samples");
  json frames = json::array();
  for (size_t k = 0; k < views.size(); ++k) {
    if (std::abs(views[k].time_s - trace.samples[k].time_s) > kSameTime_s)
      throw std::invalid_argument("frames: view " + std::to_string(k) + " is at " +
                                  std::to_string(views[k].time_s) + " s, its trace sample at " +
                                  std::to_string(trace.samples[k].time_s) + " s");
    frames.push_back(frame_json(views[k], trace.samples[k]));
  }
  AtomicFile file(path);
  file.stream() << json{{"format", "handover-bullet-frames"}, {"version", 1}, {"frames", frames}}
                << '\n';
  file.commit();
}

}  // namespace handover
