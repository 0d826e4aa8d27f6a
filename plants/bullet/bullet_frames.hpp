#pragma once
// The frames file of a Bullet run: at every trace sample the time, the true grasp mode, the
// hand command in force, every box of the scene and each arm's chain, as JSON a viewer reads
// (tools/plot/plot_frames.py draws it; the format is in docs/bullet_plant.md, "Looking at a
// run").
#include <string>
#include <vector>

#include "core/trace.hpp"
#include "plants/bullet/bullet_plant.hpp"

namespace handover {

// `views[k]` is the plant at `trace.samples[k]` (the same times); written atomically.
void write_bullet_frames(const std::vector<BulletView>& views, const Trace& trace,
                         const std::string& path);

}  // namespace handover
