#pragma once
// One picture of a robot at rest, as `adam render` and the report's cards draw it.

#include "core/image.h"
#include "core/result.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "robot/assemble.h"
#include "robot/robot.h"

namespace adam::app {

/// `robot` assembled at rest, drawn by `renderer` through the camera `camera` describes
/// (its aspect is taken from the renderer).
core::Result<core::Image> render_still(render::Renderer& renderer, const robot::Robot& robot,
                                       render::CameraDef camera, const robot::Geometry& geometry = {});

}  // namespace adam::app
