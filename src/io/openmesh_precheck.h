#pragma once
// Structure checks of OFF and PLY files, run before OpenMesh's parsers see them. OpenMesh
// trusts every count it reads: a face that claims 2^32 corners pushes that many handles, a
// header that claims 10^9 vertices reserves them, a value that does not parse leaves the
// stream failed and the loops running on garbage (fuzz_mesh_off, fuzz_mesh_ply). These walks
// read every count and value of the file without allocating, so what OpenMesh reads next is
// known to be there; anything OpenMesh would misread from a stream (a comment, counts on the
// header line, face colours, binary OFF) is refused by name instead.
// Both throw jz::Error(ParseError) "NAME:LINE: what is wrong".
#include <string>
#include <string_view>

namespace jz::io {

/// ASCII OFF as OpenMesh reads it from a stream: a header line ([ST][C][N]OFF), a line of
/// vertex, face and edge counts, one vertex per line (3 coordinates, then anything numeric),
/// one face per line ("n i1 .. in", n >= 3, indices below the vertex count), nothing after.
void checkOffStructure(std::string_view bytes, const std::string& name);

/// PLY (ascii, binary little or big endian): a well-formed header with element counts and
/// known property types, a vertex element with x, y, z and a face element with a vertex
/// index list, and a body that holds exactly what the header declares (ascii: one element per
/// line with one value per scalar property and as many as each list's count says; binary:
/// exactly the bytes these sizes and list counts add up to).
void checkPlyStructure(std::string_view bytes, const std::string& name);

}  // namespace jz::io
