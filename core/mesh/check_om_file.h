#pragma once
#include <cstdint>
#include <istream>
#include <string>

namespace fc {

// What makes an OpenMesh .om file unsafe to hand to OpenMesh's OM reader, or "" if nothing
// does (a file OpenMesh refuses cleanly, e.g. a bad magic, also passes: it fails the load).
// The reader trusts the chunk headers: it asserts (abort, Debian builds OpenMesh with
// assertions) on a position/normal/colour/texcoord/status chunk whose dimension is not the one
// it expects (found by fuzz_mesh_om), asserts inside custom-property restore when the block
// size disagrees with the mesh it has built so far, and loops over the header's element
// counts without checking for the end of the file in the topology chunks. This walks the
// chunk stream as the reader will (OM format 1.x/2.x, little-endian) and checks each chunk's
// dimension and that its data fits in the bytes that are left.
std::string omFileProblem(std::istream& in, std::uintmax_t fileBytes);

}  // namespace fc
