#pragma once
// One picture of a robot at rest, as `adam render` draws it.

#include "core/image.h"
#include "core/result.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "robot/assemble.h"
#include "robot/robot.h"

namespace adam::app {

/// The camera that frames `scene`'s robot in `mode` for a picture of aspect `aspect`.
render::Camera frame_robot(const render::Scene& scene, render::CameraMode mode, double aspect);

/// `robot` assembled at rest, drawn by `renderer`.
core::Result<core::Image> render_still(render::Renderer& renderer, const robot::Robot& robot,
                                       render::CameraMode mode, const robot::Geometry& geometry = {});

}  // namespace adam::app
