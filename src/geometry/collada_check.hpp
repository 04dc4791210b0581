#pragma once
// Structural check of a Collada document before assimp reads it (not installed).

#include <string>

namespace placecover::geometry::detail {

/// Refuses a Collada document assimp 5.2 cannot read safely. It reads the file with pugixml, as
/// assimp does, and refuses: not well-formed XML; no <COLLADA> element; an array whose
/// 'count' differs from the values it holds; an accessor that reads past its array; a primitive
/// (<triangles>, <polylist>, ...) without <input> or <p>, whose index count disagrees with its
/// 'count', <vcount> and inputs, or whose indices exceed their sources. On such files assimp
/// aborts (ai_assert) or allocates gigabytes (18 GB and 68 s for an 8 KB file in a Release build).
/// @throws ParseError naming @p file, the element and its line
void checkCollada(const std::string& xml, const std::string& file);

}  // namespace placecover::geometry::detail
