#include "placecover/collision/acm.hpp"

#include <string>

#include "placecover/core/error.hpp"

namespace placecover::collision {

const char* toString(AllowReason reason) {
  switch (reason) {
    case AllowReason::kChecked:
      return "checked";
    case AllowReason::kAdjacent:
      return "adjacent";
    case AllowReason::kRigid:
      return "rigid";
    case AllowReason::kStatic:
      return "static";
    case AllowReason::kStaticColliding:
      return "static-colliding";
    case AllowReason::kSrdf:
      return "srdf";
    case AllowReason::kUser:
      return "user";
    case AllowReason::kDefault:
      return "default";
    case AllowReason::kNever:
      return "never";
    case AllowReason::kAlways:
      return "always";
  }
  return "unknown";
}

AllowedCollisionMatrix::AllowedCollisionMatrix(int num_links) : n_(num_links) {
  if (num_links < 0) {
    throw InvalidArgument("AllowedCollisionMatrix: expected num_links >= 0, got " +
                          std::to_string(num_links));
  }
  m_.assign(static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_), 0);
}

void AllowedCollisionMatrix::allow(int a, int b, AllowReason reason) {
  if (a < 0 || b < 0 || a >= n_ || b >= n_) {
    throw InvalidArgument("AllowedCollisionMatrix::allow: expected link indices in [0, " +
                          std::to_string(n_) + "), got " + std::to_string(a) + ", " +
                          std::to_string(b));
  }
  if (reason == AllowReason::kChecked) {
    throw InvalidArgument("AllowedCollisionMatrix::allow: reason must not be kChecked");
  }
  if (a == b || allowed(a, b)) return;
  m_[index(a, b)] = static_cast<std::uint8_t>(reason);
  m_[index(b, a)] = static_cast<std::uint8_t>(reason);
}

std::vector<AllowedPair> AllowedCollisionMatrix::pairs() const {
  std::vector<AllowedPair> out;
  for (int a = 0; a < n_; ++a) {
    for (int b = a + 1; b < n_; ++b) {
      if (reason(a, b) != AllowReason::kChecked) out.push_back({a, b, reason(a, b)});
    }
  }
  return out;
}

int AllowedCollisionMatrix::count(AllowReason r) const {
  int c = 0;
  for (int a = 0; a < n_; ++a) {
    for (int b = a + 1; b < n_; ++b) c += (reason(a, b) == r) ? 1 : 0;
  }
  return c;
}

}  // namespace placecover::collision
