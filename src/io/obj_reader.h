#pragma once
// A strict OBJ reader (geometry only: v and f; texture coordinates, normals, groups and
// materials are checked for form and ignored). Strict because silently dropping a face or
// reading a NaN as 0 makes a cut go wrong far from its cause: every coordinate must be a
// finite double, every face index must name an existing vertex (negative indices count back
// from the last vertex read, as the OBJ specification says), and any other malformed line is
// an error naming file and line. Coordinates are parsed at full double precision
// (std::from_chars), which OpenMesh's OBJ reader (float) does not.
#include <string>
#include <string_view>

#include "io/raw_mesh.h"

namespace jz::io {

/// Parses OBJ text; name is what error messages call the file. Throws
/// jz::Error(ParseError) "NAME:LINE: what is wrong".
RawMesh parseObj(std::string_view text, const std::string& name);

}  // namespace jz::io
