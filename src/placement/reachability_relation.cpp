#include "placecover/placement/reachability_relation.hpp"

#include <tbb/parallel_for.h>

namespace placecover::placement {

ReachabilityRelation reachabilityRelation(const std::vector<Eigen::Isometry3d>& G,
                                          const coverage::TargetPoints& T,
                                          const reachability::ReachabilityMap& map,
                                          const coverage::TaskSettings& task,
                                          const RelationSettings& settings) {
  std::vector<Bitset> all(G.size(), Bitset(T.size()));
  tbb::parallel_for(std::size_t{0}, G.size(), [&](std::size_t g) {
    const Eigen::Isometry3d X_BW = G[g].inverse();
    Bitset& set = all[g];
    for (std::size_t t = 0; t < T.size(); ++t) {
      const Eigen::Vector3d p_B = X_BW * (T.p_W[t] + task.standoff * T.n_W[t]);
      const float q = settings.use_orientation
                          ? map.quality(p_B, X_BW.linear() * (-T.n_W[t]), task.normal_tolerance)
                          : map.quality(p_B);
      if (q > settings.lambda) set.set(t);
    }
  });
  ReachabilityRelation r;
  r.initial_count.resize(G.size(), 0);
  for (std::size_t g = 0; g < G.size(); ++g) {
    r.initial_count[g] = static_cast<int>(all[g].count());
    if (r.initial_count[g] == 0) continue;
    r.pose.push_back(static_cast<int>(g));
    r.sets.push_back(std::move(all[g]));
  }
  return r;
}

}  // namespace placecover::placement
