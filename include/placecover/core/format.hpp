#pragma once
/// @file
/// Numbers in messages: the one formatting the error and status texts use.

#include <string>

namespace placecover {

/// @p v as an ostream prints it with @p precision significant digits (default 6: "0.05",
/// "1e+06").
std::string formatNumber(double v, int precision = 6);

}  // namespace placecover
