#include "placecover/geometry/point_index.hpp"

#include <algorithm>
#include <nanoflann.hpp>

namespace placecover::geometry {

namespace {
struct Cloud {
  std::vector<Eigen::Vector3d> pts;
  // NOLINTNEXTLINE(readability-identifier-naming): name required by nanoflann
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  // NOLINTNEXTLINE(readability-identifier-naming): name required by nanoflann
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return pts[i][static_cast<int>(d)]; }
  template <class BBox>
  // NOLINTNEXTLINE(readability-identifier-naming): name required by nanoflann
  bool kdtree_get_bbox(BBox& /*bb*/) const {
    return false;
  }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud,
                                                 3, std::size_t>;
}  // namespace

struct PointIndex::Impl {
  Cloud cloud;
  Tree tree;
  explicit Impl(std::vector<Eigen::Vector3d> p)
      : cloud{std::move(p)}, tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    tree.buildIndex();
  }
};

PointIndex::PointIndex(std::vector<Eigen::Vector3d> points)
    : impl_(std::make_unique<Impl>(std::move(points))) {}
PointIndex::~PointIndex() = default;
PointIndex::PointIndex(PointIndex&&) noexcept = default;
PointIndex& PointIndex::operator=(PointIndex&&) noexcept = default;

void PointIndex::radiusSearch(const Eigen::Vector3d& p, double radius,
                              std::vector<int>& out) const {
  out.clear();
  if (impl_->cloud.pts.empty()) return;
  std::vector<std::pair<std::size_t, double>> hits;
  nanoflann::SearchParams params;
  params.sorted = false;
  const double q[3] = {p.x(), p.y(), p.z()};
  impl_->tree.radiusSearch(q, radius * radius, hits, params);
  out.reserve(hits.size());
  for (const auto& h : hits) out.push_back(static_cast<int>(h.first));
  std::sort(out.begin(), out.end());
}

const std::vector<Eigen::Vector3d>& PointIndex::points() const { return impl_->cloud.pts; }
std::size_t PointIndex::size() const { return impl_->cloud.pts.size(); }

}  // namespace placecover::geometry
