#include "compile/scene_model.h"

namespace liftplan {
namespace {

template <typename T>
int FindByName(const std::vector<T>& items, const std::string& name) {
  for (size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

int SceneModel::FindBody(const std::string& n) const { return FindByName(bodies, n); }
int SceneModel::FindRope(const std::string& n) const { return FindByName(ropes, n); }
int SceneModel::FindController(const std::string& n) const { return FindByName(controllers, n); }
int SceneModel::FindActuator(const std::string& n) const { return FindByName(actuators, n); }

int SceneModel::FreeDofCount() const {
  int n = 0;
  for (const Body& b : bodies) {
    n += 6 - b.primary.SuppressedCount();
    for (const Coupling& c : b.extra) n -= c.SuppressedCount();
  }
  return n;
}

}  // namespace liftplan
