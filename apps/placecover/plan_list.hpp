#pragma once
// `placecover plan --list`: the registered strategies and every setting.
#include <string>

namespace placecover::app {

/// The strategies by kind (name, description) and the settings table (key, unit, defaults of
/// mode best and mode paper, allowed range or names, meaning).
std::string planListing();

}  // namespace placecover::app
