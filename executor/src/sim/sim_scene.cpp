// The simulated camera's scene of a table world.
#include "lookahead/executor/sim/sim_scene.hpp"

namespace lookahead::executor {

robot::perception::Scene sim_scene(const TableWorld& world, const SimCamera& camera,
                                   unsigned frame_seed, bool wooden) {
  namespace per = robot::perception;
  per::Scene scene;
  if (wooden) scene.table = per::Table::wooden();
  scene.camera_to_robot = per::look_at({camera.eye.x, camera.eye.y, camera.eye.z},
                                       {camera.target.x, camera.target.y, camera.target.z});
  scene.seed = frame_seed;
  scene.add_basket(world.basket_centre().x, world.basket_centre().y, FruitGeometry::basket_radius,
                   FruitGeometry::basket_height);
  for (const auto& fruit : world.table()) {
    if (!world.visible(fruit)) continue;
    if (fruit.object_class == "banana") {
      scene.add_banana(fruit.position.x, fruit.position.y, fruit.yaw);
    } else {
      scene.add_apple(fruit.position.x, fruit.position.y, FruitGeometry::apple_radius);
    }
  }
  return scene;
}

}  // namespace lookahead::executor
