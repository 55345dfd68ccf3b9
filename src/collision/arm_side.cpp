// The arm side of a collision checker (checker_impl.h: ArmSide), kept for the process: a task builds a checker
// for every motion, and most of them share the arm, the held block and the self padding. Building it (the
// shapes' reach bounds, the fixed pairs' distances, the cover balls, the matrix's link names) took half of each
// build's instructions.

#include "checker_impl.h"

#include <mutex>

namespace puma_blocks {
namespace {

// Enough for every arm side one task uses (held or not, each block, a few paddings); the oldest goes first.
constexpr std::size_t kKept = 32;

struct ArmSideStore {
  std::mutex mutex;
  std::vector<std::pair<ArmKey, std::shared_ptr<const ArmSide>>> kept;
};

ArmSideStore& store() {
  static ArmSideStore s;
  return s;
}

bool armShape(const ObjectId& id) { return id.kind == ObjectId::Kind::Link || id.kind == ObjectId::Kind::HeldBlock; }

bool sameId(const ObjectId& a, const ObjectId& b) { return a.kind == b.kind && a.index == b.index; }

}  // namespace

bool ArmKey::matches(const ArmKey& other) const {
  if (robot_address != other.robot_address || robot.expired() || other.robot.expired()) return false;
  if (self_padding != other.self_padding || held_block != other.held_block || held_name != other.held_name ||
      block_radius != other.block_radius || block_height != other.block_height ||
      held_in_tool.matrix() != other.held_in_tool.matrix() || disabled != other.disabled ||
      matrix_robot != other.matrix_robot ||
      arm_contacts.size() != other.arm_contacts.size())
    return false;
  for (std::size_t i = 0; i < arm_contacts.size(); ++i)
    if (!sameId(arm_contacts[i].first, other.arm_contacts[i].first) ||
        !sameId(arm_contacts[i].second, other.arm_contacts[i].second))
      return false;
  return true;
}

ArmKey CollisionChecker::Impl::armKey(const SelfCollisionMatrix& matrix) const {
  ArmKey key;
  key.robot = robot;
  key.robot_address = robot.get();
  key.self_padding = self_padding;
  key.held_block = world.held_block;
  if (world.held_block >= 0) {
    key.held_name = scene.block_names[static_cast<std::size_t>(world.held_block)];
    key.block_radius = scene.block_radius;
    key.block_height = scene.block_height;
    key.held_in_tool = world.held_in_tool;
  }
  key.disabled = matrix.disabled;
  key.matrix_robot = matrix.robot;
  for (const auto& c : world.allowed_contacts)
    if (armShape(c.first) && armShape(c.second)) key.arm_contacts.push_back(c);
  return key;
}

std::shared_ptr<const ArmSide> CollisionChecker::Impl::findArmSide(const ArmKey& key) {
  ArmSideStore& s = store();
  const std::lock_guard<std::mutex> lock(s.mutex);
  for (const auto& [k, arm] : s.kept)
    if (k.matches(key)) return arm;
  return nullptr;
}

void CollisionChecker::Impl::adopt(const ArmSide& arm) { static_cast<ArmSide&>(*this) = arm; }

void CollisionChecker::Impl::storeArmSide(ArmKey key) const {
  if (!key.robot_address) return;  // no key was made (a held block out of range)
  auto arm = std::make_shared<const ArmSide>(static_cast<const ArmSide&>(*this));
  ArmSideStore& s = store();
  const std::lock_guard<std::mutex> lock(s.mutex);
  for (const auto& [k, kept] : s.kept)
    if (k.matches(key)) return;  // another thread stored it meanwhile
  if (s.kept.size() == kKept) s.kept.erase(s.kept.begin());
  s.kept.emplace_back(std::move(key), std::move(arm));
}

}  // namespace puma_blocks
