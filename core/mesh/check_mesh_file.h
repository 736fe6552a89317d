#pragma once
#include <filesystem>
#include <string>

namespace fc {

// What makes a PLY, OFF, OBJ or OM (check_om_file.h) file unsafe to hand to OpenMesh, or "" if nothing does (other
// extensions always pass). Their readers trust the file: a PLY "property" line before any
// "element" line dereferences an empty list (SEGV in can_u_read), and a face that declares
// two billion corners in a binary OFF or PLY is read corner by corner past the end of the
// file, and the OBJ reader asserts on a face corner without a vertex index (all found by
// tests/fuzz). This walks the header and the element records (list lengths
// only, not values) and checks that every declared count fits in the bytes that are there.
std::string meshFileProblem(const std::filesystem::path& path, const std::string& lowerExt);

}  // namespace fc
