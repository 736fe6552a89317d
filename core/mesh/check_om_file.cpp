#include "core/mesh/check_om_file.h"

#include <OpenMesh/Core/IO/OMFormat.hh>
#include <OpenMesh/Core/IO/writer/OMWriter.hh>

#include <cstring>

namespace fc {
namespace {

namespace om = OpenMesh::IO::OMFormat;
using Chunk = om::Chunk;
using Bytes = std::uintmax_t;

// The bytes of the file still ahead of the reader: every declared size is checked against it.
class Cursor {
 public:
  Cursor(std::istream& in, Bytes left) : in_(in), left_(left) {}
  bool read(void* dst, Bytes n) {
    if (n > left_ || !in_.read(static_cast<char*>(dst), std::streamsize(n))) return false;
    left_ -= n;
    return true;
  }
  bool skip(Bytes n) {
    if (n > left_) return false;
    in_.ignore(std::streamsize(n));
    left_ -= n;
    return true;
  }
  Bytes left() const { return left_; }

 private:
  std::istream& in_;
  Bytes left_;
};

std::uint32_t le32(const unsigned char* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

const char* entityName(unsigned e) {
  switch (e) {
    case Chunk::Entity_Vertex: return "vertex";
    case Chunk::Entity_Face: return "face";
    case Chunk::Entity_Edge: return "edge";
    case Chunk::Entity_Halfedge: return "halfedge";
    case Chunk::Entity_Mesh: return "mesh";
    default: return "unknown-entity";
  }
}

const char* typeName(unsigned t) {
  switch (t) {
    case Chunk::Type_Pos: return "position";
    case Chunk::Type_Normal: return "normal";
    case Chunk::Type_Texcoord: return "texcoord";
    case Chunk::Type_Status: return "status";
    case Chunk::Type_Color: return "colour";
    case Chunk::Type_Custom: return "custom";
    case Chunk::Type_Topology: return "topology";
    default: return "unknown-type";
  }
}

// The dimension OpenMesh's reader asserts for a standard chunk type (0: no assertion).
// Applied to every entity, which is stricter than the reader for chunks it skips: no writer
// produces, say, a 2D colour, so refusing one loses nothing.
size_t expectedDimension(unsigned type) {
  switch (type) {
    case Chunk::Type_Pos:
    case Chunk::Type_Normal:
    case Chunk::Type_Color: return 3;
    case Chunk::Type_Texcoord: return 2;
    case Chunk::Type_Status: return 1;
    default: return 0;
  }
}

}  // namespace

std::string omFileProblem(std::istream& in, Bytes fileBytes) {
  unsigned char h[16];
  if (fileBytes < sizeof h || !in.read(reinterpret_cast<char*>(h), sizeof h)) return {};  // OpenMesh refuses it
  // Magic, mesh kind and version as OpenMesh's can_u_read and read_binary test them: a file
  // they refuse never reaches the chunk code, so it is not this check's business.
  if (h[0] != 'O' || h[1] != 'M' || (h[2] != 'T' && h[2] != 'Q' && h[2] != 'P')) return {};
  const om::uint8 version = h[3];
  if (version > OpenMesh::IO::_OMWriter_::get_version()) return {};
  // Counts as the reader uses them (little-endian; OpenMesh swaps on big-endian hosts only).
  const Bytes nv = le32(h + 4), nf = le32(h + 8), ne = le32(h + 12);
  Cursor cur(in, fileBytes - sizeof h);

  for (int k = 0;; ++k) {
    om::uint16 raw = 0;
    unsigned char rb[2];
    if (!cur.read(rb, 2)) return {};  // the reader stops at the end of the file too
    raw = om::uint16(rb[0] | rb[1] << 8);
    Chunk::Header ch;
    ch << raw;  // OpenMesh's own decoding of the 16 header bits
    const std::string where = "chunk " + std::to_string(k) + " (" + entityName(ch.entity_) + " " +
                              typeName(ch.type_) + ")";
    if (ch.name_) {
      unsigned char len = 0;
      if (!cur.read(&len, 1) || !cur.skip(len)) return where + ": its property name is cut off";
    }
    Bytes count = 0;
    switch (ch.entity_) {
      case Chunk::Entity_Vertex: count = nv; break;
      case Chunk::Entity_Face: count = nf; break;
      case Chunk::Entity_Edge: count = ne; break;
      case Chunk::Entity_Halfedge: count = 2 * ne; break;
      case Chunk::Entity_Mesh: count = 1; break;
      case Chunk::Entity_Sentinel: return {};
      default: return {};  // the reader returns false on it: a clean refusal
    }
    if (ch.type_ == Chunk::Type_Custom) {
      // Restoring a custom property asserts that its block size matches the property's size
      // in the mesh built so far, which a damaged file easily breaks. The avatar meshes
      // carry none, so refuse them rather than hand over a file that can abort the process.
      return where + ": custom property chunks are not supported";
    }
    if (const size_t d = expectedDimension(ch.type_); d && om::dimensions(ch) != d)
      return where + " has dimension " + std::to_string(om::dimensions(ch)) + ", the format's is " + std::to_string(d);

    const bool v = ch.entity_ == Chunk::Entity_Vertex, f = ch.entity_ == Chunk::Entity_Face;
    const Bytes intSize = Bytes(1) << ch.bits_;  // topology indices: 8, 16, 32 or 64 bits
    Bytes need = 0;
    if ((v || f) && (ch.type_ == Chunk::Type_Pos || ch.type_ == Chunk::Type_Normal) &&
        (v || ch.type_ == Chunk::Type_Normal)) {
      // Read as float or double triples by bits_ alone; any other size the reader does not
      // read at all and loses its place in the stream.
      if (ch.bits_ != Chunk::Float_32 && ch.bits_ != Chunk::Float_64)
        return where + ": scalar size code " + std::to_string(ch.bits_) + " is neither float nor double";
      need = count * (ch.bits_ == Chunk::Float_32 ? 12 : 24);
    } else if ((v || ch.entity_ == Chunk::Entity_Halfedge) && ch.type_ == Chunk::Type_Texcoord) {
      // Two floats, whatever the header says, for vertices and (finding #28) halfedges alike:
      // sized by the header instead, a halfedge texcoord chunk with another scalar size put
      // this walk and the reader at different places, and the reader met a "vertex
      // position" chunk of dimension 3 where this walk had seen none (assert, abort).
      need = count * 8;
    } else if ((v || f) && ch.type_ == Chunk::Type_Color) {
      need = count * 3;  // RGB bytes
    } else if (ch.type_ == Chunk::Type_Status && ch.entity_ != Chunk::Entity_Mesh) {
      need = count * 4;  // StatusInfo's unsigned int
    } else if (ch.type_ == Chunk::Type_Topology && (v || ch.entity_ == Chunk::Entity_Halfedge)) {
      // Finding #27 (fuzz_mesh_om, issue 21's campaign): before format 2.0 the reader adds faces
      // by their corners (add_face), which walks the halfedges already around each corner. A
      // vertex or halfedge topology chunk (2.0's, which no 1.x writer made) in such a file
      // leaves vertices pointing at halfedges that do not exist, and add_face asserts on them
      // (OpenMesh's is_valid_handle in ArrayKernel::halfedge: an abort in Debian's build).
      if (version < om::mk_version(2, 0))
        return where + ": vertex and halfedge topology came with format 2.0, this file is version " +
               std::to_string(om::major_version(version)) + "." + std::to_string(om::minor_version(version)) +
               " (its faces are added by their corners)";
      need = count * intSize * (v ? 1 : 3);  // per halfedge: next, to-vertex, face
    } else if (ch.type_ == Chunk::Type_Topology && f) {
      if (version >= om::mk_version(2, 0)) {
        need = count * intSize;  // one halfedge per face
      } else if (h[2] != 'P') {
        need = count * intSize * (h[2] == 'T' ? 3 : 4);
      } else {
        // Polygons before 2.0: each face is a 16-bit corner count, then its corners. The
        // reader has no end-of-file check here, so every count must fit.
        for (Bytes i = 0; i < count; ++i) {
          unsigned char c[2];
          if (!cur.read(c, 2)) return where + ": face " + std::to_string(i) + " is cut off";
          if (!cur.skip(Bytes(c[0] | c[1] << 8) * intSize))
            return where + ": face " + std::to_string(i) + " declares more corners than the file holds";
        }
        continue;
      }
    } else {
      // Everything else the reader skips by the size the header implies.
      need = count * om::vector_size(ch);
    }
    // Sizes are at most 2^33 elements times 48 bytes: no overflow in 64 bits.
    if (!cur.skip(need))
      return where + " needs " + std::to_string(need) + " bytes, " + std::to_string(cur.left()) + " are left";
  }
}

}  // namespace fc
