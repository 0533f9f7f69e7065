#pragma once
// Pictures of a robot at rest: what `adam render` draws, and the report's cards.

#include <string>
#include <vector>

#include "core/image.h"
#include "core/result.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "robot/assemble.h"
#include "robot/robot.h"

namespace adam::media {

inline constexpr int kStillWidth = 480;   ///< px, of StillCamera's pictures
inline constexpr int kStillHeight = 360;  ///< px

/// `robot` assembled at rest, drawn by `renderer` through the camera `camera` describes
/// (its aspect is taken from the renderer), with `labels` (none, or a text per module)
/// next to the modules.
core::Result<core::Image> render_still(render::Renderer& renderer, const robot::Robot& robot,
                                       render::CameraDef camera, const robot::Geometry& geometry = {},
                                       const std::vector<std::string>& labels = {});

/// Draws robots at rest into PNG pictures of kStillWidth x kStillHeight, framed closer
/// than a movie: a card shows the body, not the ground.
class StillCamera {
 public:
  static core::Result<StillCamera> create();
  /// The PNG bytes of `robot` at rest.
  core::Result<std::string> png(const robot::Robot& robot, const robot::Geometry& geometry);

 private:
  explicit StillCamera(render::Renderer renderer) : m_renderer(std::move(renderer)) {}
  render::Renderer m_renderer;
};

}  // namespace adam::media
