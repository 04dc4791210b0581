placecover_add_layer(reachability
  SOURCES direction_set.cpp reachability_map.cpp map_build.cpp map_file.cpp map_cache.cpp
          map_slice.cpp slice_image.cpp
  DEPS placecover::collision placecover::robot placecover::core Eigen3::Eigen
  PRIVATE_DEPS TBB::tbb PkgConfig::ZSTD PNG::PNG)
