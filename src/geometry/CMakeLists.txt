placecover_add_layer(geometry
  SOURCES se3.cpp mesh.cpp collada_check.cpp surface_sampling.cpp point_index.cpp
          convex_hull.cpp
  DEPS placecover::core Eigen3::Eigen
  PRIVATE_DEPS assimp::assimp nanoflann::nanoflann PkgConfig::PUGIXML PkgConfig::QHULL)
