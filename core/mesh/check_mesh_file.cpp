#include "core/mesh/check_mesh_file.h"

#include "core/mesh/check_om_file.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace fc {
namespace {

using Bytes = std::uintmax_t;

// One PLY property: a scalar of `size` bytes, or a list (count of countSize bytes, then items).
struct PlyProperty {
  int size = 0;
  bool list = false;
  int countSize = 0;
  bool countSigned = false;
};
struct PlyElement {
  std::string name;
  Bytes count = 0;
  std::vector<PlyProperty> properties;
};

int plyScalarSize(const std::string& t, bool* isSigned = nullptr) {
  static const struct { const char* name; int size; bool sign; } types[] = {
      {"char", 1, true},    {"int8", 1, true},    {"uchar", 1, false},  {"uint8", 1, false},
      {"short", 2, true},   {"int16", 2, true},   {"ushort", 2, false}, {"uint16", 2, false},
      {"int", 4, true},     {"int32", 4, true},   {"uint", 4, false},   {"uint32", 4, false},
      {"float", 4, true},   {"float32", 4, true}, {"double", 8, true},  {"float64", 8, true}};
  for (const auto& e : types)
    if (t == e.name) {
      if (isSigned) *isSigned = e.sign;
      return e.size;
    }
  return 0;
}

bool parseCount(const std::string& s, Bytes& out) {
  if (s.empty() || s.size() > 12) return false;
  out = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    out = out * 10 + Bytes(c - '0');
  }
  return true;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
  return s;
}

// Reads a little/big-endian integer of n bytes; false at end of file.
bool readInt(std::istream& in, int n, bool bigEndian, bool isSigned, long long& out) {
  unsigned char b[8];
  if (!in.read(reinterpret_cast<char*>(b), n)) return false;
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= std::uint64_t(b[bigEndian ? n - 1 - i : i]) << (8 * i);
  if (isSigned && n < 8 && (v >> (8 * n - 1)) & 1) v |= ~std::uint64_t(0) << (8 * n);  // sign-extend
  out = static_cast<long long>(v);
  return true;
}

std::string plyProblem(std::istream& in, Bytes fileBytes) {
  std::string line;
  if (!std::getline(in, line) || trimmed(line) != "ply") return "does not start with 'ply'";
  std::string format;
  std::vector<PlyElement> elements;
  bool ended = false;
  for (int n = 2; !ended && n < 100000 && std::getline(in, line); ++n) {
    std::istringstream ls(trimmed(line));
    std::string key;
    ls >> key;
    const std::string at = "header line " + std::to_string(n) + ": ";
    // OpenMesh reads the header as one stream of words, not as lines (only a comment's rest
    // is taken as a line), so a word too many on a line is read as the next keyword: a
    // vertical tab made "property float x\vproperty floces" one line here but two
    // properties there, the second one's name swallowed "end_header", and the reader looped
    // at the end of the file for ever (fuzz_mesh_ply, ../shared/findings). Each keyword's
    // line must hold exactly the words it takes, so both readings agree.
    std::vector<std::string> words;
    {
      std::istringstream ws(trimmed(line));
      for (std::string w; ws >> w;) words.push_back(w);
    }
    const auto wordsAre = [&](std::size_t want, const char* what) {
      if (words.size() == want) return std::string();
      return at + "'" + key + "' takes " + what + ", the line has " + std::to_string(words.size()) + " words";
    };
    if (key == "end_header") {
      if (auto problem = wordsAre(1, "no words after it"); !problem.empty()) return problem;
      ended = true;
    } else if (key == "comment" || key.empty()) {
    } else if (key == "obj_info") {
      // OpenMesh does not know obj_info: it reads each word after it as a keyword.
      for (std::size_t i = 1; i < words.size(); ++i)
        if (words[i] == "comment" || words[i] == "element" || words[i] == "property" || words[i] == "end_header" ||
            words[i] == "format")
          return at + "obj_info holds the keyword '" + words[i] + "'";
    } else if (key == "format") {
      if (auto problem = wordsAre(3, "a format and a version"); !problem.empty()) return problem;
      std::string version;
      ls >> format >> version;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        return at + "unknown format '" + format + "'";
      // OpenMesh's header parser spins forever on a version that is not a number.
      if (version != "1.0") return at + "unknown PLY version '" + version + "'";
    } else if (key == "element") {
      if (auto problem = wordsAre(3, "a name and a count"); !problem.empty()) return problem;
      PlyElement e;
      std::string count;
      ls >> e.name >> count;
      if (e.name.empty()) return at + "element without a name";
      // Every record takes at least one byte, so no honest file declares more records than bytes.
      if (!parseCount(count, e.count) || e.count > fileBytes)
        return at + "element '" + e.name + "' declares an impossible count '" + count + "'";
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) return at + "property before any element";
      std::string type, countType, itemType;
      ls >> type;
      PlyProperty p;
      if (type == "list") {
        ls >> countType >> itemType;
        p.list = true;
        p.countSize = plyScalarSize(countType, &p.countSigned);
        p.size = plyScalarSize(itemType);
        if (p.countSize == 0 || p.size == 0) return at + "unknown list type '" + countType + " " + itemType + "'";
      } else {
        p.size = plyScalarSize(type);
        if (p.size == 0) return at + "unknown property type '" + type + "'";
      }
      std::string name;
      if (!(ls >> name)) return at + "property without a name";
      if (auto problem = wordsAre(p.list ? 5 : 3, p.list ? "'list', two types and a name" : "a type and a name"); !problem.empty())
        return problem;
      elements.back().properties.push_back(p);
    } else {
      return at + "unknown keyword '" + key + "'";
    }
  }
  if (!ended) return "no end_header";
  if (format.empty()) return "no format line";

  const bool binary = format != "ascii";
  const bool big = format == "binary_big_endian";
  // Position kept by hand and records skipped with ignore(): tellg()/seekg() per record drop
  // the stream buffer, which made this walk slower than OpenMesh's own read on large files.
  Bytes pos = Bytes(std::max<std::streamoff>(0, in.tellg()));
  const auto skip = [&](Bytes n) {
    if (n > fileBytes - std::min(pos, fileBytes)) return false;
    in.ignore(std::streamsize(n));
    pos += n;
    return bool(in);
  };
  for (const auto& e : elements) {
    bool hasList = false;
    Bytes recordBytes = 0;
    for (const auto& p : e.properties) {
      hasList |= p.list;
      recordBytes += Bytes(p.list ? p.countSize : p.size);
    }
    const std::string cut = "element '" + e.name + "' is cut off (" + std::to_string(e.count) + " declared)";
    if (binary && !hasList) {  // fixed-size records: skip them in one step
      if (!skip(recordBytes * e.count)) return cut;
      continue;
    }
    std::string tok;
    for (Bytes r = 0; r < e.count; ++r) {
      for (const auto& p : e.properties) {
        long long items = 0;
        if (binary) {
          if (!p.list) {
            if (!skip(Bytes(p.size))) return cut;
            continue;
          }
          if (!readInt(in, p.countSize, big, p.countSigned, items)) return cut;
          pos += Bytes(p.countSize);
        } else {
          if (!(in >> tok)) return cut;
          if (!p.list) continue;
          Bytes u = 0;
          if (!parseCount(tok, u)) return "element '" + e.name + "' record " + std::to_string(r) + ": list length '" + tok + "'";
          items = static_cast<long long>(u);
        }
        // A list longer than the bytes left is a lie, however it would be read.
        if (items < 0 || Bytes(items) > fileBytes - std::min(pos, fileBytes))
          return "element '" + e.name + "' record " + std::to_string(r) + " declares a list of " + std::to_string(items);
        if (binary) {
          if (!skip(Bytes(items) * Bytes(p.size))) return cut;
        } else {
          for (long long i = 0; i < items; ++i)
            if (!(in >> tok)) return cut;
        }
      }
    }
  }
  return {};
}

// A text OFF record: whitespace-separated numbers only, at least `minNumbers` of them; the
// first `integers` must be whole numbers in [0, below) (a face's corner count is checked by
// the caller). OpenMesh's text reader pulls numbers from the stream wherever they are, so one
// stray byte or a short line shifts every later read (a face "count" taken from a coordinate:
// a 1 GiB allocation, found by fuzz_mesh_off).
bool numbersOnly(const std::string& line, std::size_t minNumbers, std::size_t integers, long long below) {
  std::istringstream ls(line);
  std::string tok;
  std::size_t n = 0;
  while (ls >> tok) {
    // Decimal numbers, and "nan"/"inf" (the loader names those itself: NonFiniteCoordinates).
    std::string word = tok.substr(tok[0] == '-' || tok[0] == '+' ? 1 : 0);
    for (char& c : word) c = char(std::tolower(static_cast<unsigned char>(c)));
    const bool nonFinite = word == "nan" || word == "inf" || word == "infinity";
    for (unsigned char c : tok)
      if (!nonFinite && !(std::isdigit(c) || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E')) return false;
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (end != tok.c_str() + tok.size()) return false;
    if (n < integers && (v != std::floor(v) || v < 0 || v >= double(below))) return false;
    ++n;
  }
  return n >= minNumbers;
}

// OFF: "[ST][C][N][4][n]OFF [BINARY]", then vertex, face and edge counts.
std::string offProblem(std::istream& in, Bytes fileBytes) {
  std::string line;
  do {
    if (!std::getline(in, line)) return "no header";
    line = trimmed(line);
  } while (line.empty() || line[0] == '#');
  std::istringstream hs(line);
  std::string magic, binaryWord;
  hs >> magic >> binaryWord;
  // The keyword exactly as OpenMesh parses it: optional ST, C, N, 4, n in this order, then OFF.
  // Anything else ("OFFOFF", found by fuzz_mesh_off) OpenMesh reads as text OFF even when
  // BINARY follows, and its text reader then loops on the binary bytes.
  std::string keyword = magic;
  for (const char* prefix : {"ST", "C", "N", "4", "n"})
    if (keyword.rfind(prefix, 0) == 0) keyword.erase(0, std::char_traits<char>::length(prefix));
  if (keyword != "OFF") return "does not start with an OFF keyword";
  const bool binary = binaryWord == "BINARY";
  // OpenMesh skips exactly one character after the keyword before it looks for BINARY, so
  // "OFF  BINARY" (two spaces) is text to it while this walk would check binary records
  // (found by scripts/fuzz-campaign.sh, fuzz_mesh_off seed 31): both must read the same.
  const std::size_t at = line.find(magic) + magic.size() + 1;
  if (binary && line.compare(at, 6, "BINARY") != 0) return "BINARY must follow the OFF keyword after one space";
  long long nv = 0, nf = 0;
  if (binary) {
    long long ne = 0;
    if (!readInt(in, 4, false, true, nv) || !readInt(in, 4, false, true, nf) || !readInt(in, 4, false, true, ne))
      return "header is cut off";
  } else {
    // OpenMesh reads the counts from the line after the keyword and ignores the rest of the
    // keyword's line; counts there would leave its counters unset (found by fuzz_mesh_off).
    if (!binaryWord.empty() && binaryWord[0] != '#') return "text after the OFF keyword on its line";
    std::string rest;
    for (std::size_t first = std::string::npos; first == std::string::npos;) {
      if (!std::getline(in, rest)) return "no vertex and face counts";
      first = rest.find_first_not_of(" \t\r");
      // OpenMesh's text reader does not skip a comment there: it loops on it for ever (found
      // by fuzz_mesh_off: "OFF\n# 4 6\n…" hung; blank lines are fine).
      if (first != std::string::npos && rest[first] == '#')
        return "a comment line before the vertex and face counts (not readable)";
    }
    // Exactly "nV nF nE": OpenMesh reads three numbers from the stream wherever they are, so
    // a short count line makes it take a coordinate as a count (found by fuzz_mesh_off).
    std::istringstream cs(rest);
    long long ne = 0;
    std::string extra;
    if (!(cs >> nv >> nf >> ne) || (cs >> extra && extra[0] != '#')) return "the count line is not 'vertices faces edges'";
  }
  if (nv < 0 || nf < 0 || Bytes(nv) > fileBytes || Bytes(nf) > fileBytes)
    return "declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces in " +
           std::to_string(fileBytes) + " bytes";
  if (binary) {
    // Without colours, homogeneous or n-D coordinates a vertex is xyz [+ normal] [+ uv] floats.
    // With them the record size depends on how the writer stored the colour, so the face
    // records cannot be found and checked before OpenMesh reads them — and it trusts their
    // corner counts (a COFF BINARY face declaring 1.2 billion corners: a 1 GiB allocation,
    // found by fuzz_mesh_off). Such files are refused rather than read unchecked.
    if (magic.find('C') != std::string::npos || magic.find('4') != std::string::npos || magic[0] == 'n')
      return "binary OFF with vertex colours or 4-D / n-D vertices (" + magic +
             ") is not supported; save it as text OFF, PLY or OBJ";
    const int vertexBytes = 12 + (magic.find('N') != std::string::npos ? 12 : 0) +
                            (magic.compare(0, 2, "ST") == 0 ? 8 : 0);
    Bytes pos = Bytes(std::max<std::streamoff>(0, in.tellg())) + Bytes(nv) * Bytes(vertexBytes);
    if (pos > fileBytes) return "vertices are cut off";
    in.ignore(std::streamsize(Bytes(nv) * Bytes(vertexBytes)));
    for (long long f = 0; f < nf; ++f) {
      long long corners = 0;
      if (!readInt(in, 4, false, true, corners)) return "face " + std::to_string(f) + " is cut off";
      pos += 4;
      if (corners < 0 || Bytes(corners) * 4 > fileBytes - std::min(pos, fileBytes))
        return "face " + std::to_string(f) + " declares " + std::to_string(corners) + " corners";
      in.ignore(std::streamsize(corners) * 4);
      pos += Bytes(corners) * 4;
    }
    return {};
  }
  // ASCII: every vertex line holds numbers only — at least what the keyword says a vertex
  // carries (x y z, + w for 4OFF, + a normal for N, + a colour for C, + u v for ST; a short
  // NOFF line made OpenMesh read the next line's numbers as its normal and, shifted, a face
  // "count" of 11111111111111111111: a 1 GiB allocation, found by fuzz_mesh_off) — then
  // every face line holds its corner count and that many vertex indices (then numbers only,
  // e.g. a colour).
  const std::size_t perVertex = 3 + (magic.find('4') != std::string::npos ? 1 : 0) +
                                (magic.find('N') != std::string::npos ? 3 : 0) +
                                (magic.find('C') != std::string::npos ? 3 : 0) + (magic.compare(0, 2, "ST") == 0 ? 2 : 0);
  for (long long v = 0; v < nv;) {
    if (!std::getline(in, line)) return "vertices are cut off";
    line = trimmed(line);
    if (line.empty() || line[0] == '#') continue;
    if (!numbersOnly(line, perVertex, 0, 0))
      return "vertex " + std::to_string(v) + " is not " + std::to_string(perVertex) + " or more numbers (" + magic + ")";
    ++v;
  }
  for (long long f = 0; f < nf;) {
    if (!std::getline(in, line)) return "faces are cut off (" + std::to_string(f) + " of " + std::to_string(nf) + ")";
    line = trimmed(line);
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fs(line);
    long long corners = 0;
    std::string tok;
    if (!(fs >> corners)) return "face " + std::to_string(f) + " does not start with its corner count";
    long long tokens = 0;
    while (fs >> tok) ++tokens;
    if (corners < 0 || corners > tokens) return "face " + std::to_string(f) + " declares " + std::to_string(corners) + " corners";
    // Only with colours (C) does OpenMesh take the rest of a face line as a line; otherwise it
    // reads the next number as the next face's corner count, and "0 0 1222…2" became a face
    // of 4 billion corners read from a failed stream (hangs growing to gigabytes; found by
    // scripts/fuzz-campaign.sh, fuzz_mesh_off, three seeds).
    if (magic.find('C') == std::string::npos && tokens > corners)
      return "face " + std::to_string(f) + " has numbers after its " + std::to_string(corners) +
             " corners (face colours need a COFF file)";
    if (!numbersOnly(line, std::size_t(corners) + 1, std::size_t(corners) + 1, std::max(nv, corners + 1)))
      return "face " + std::to_string(f) + " is not a corner count and that many vertex indices";
    ++f;
  }
  return {};
}

// OBJ: OpenMesh asserts (abort) on a face corner with no vertex index ("f /2 /3 /4").
std::string objProblem(std::istream& in) {
  std::string line, tok;
  for (long long n = 1; std::getline(in, line); ++n) {
    std::istringstream ls(line);
    if (!(ls >> tok) || tok != "f") continue;
    while (ls >> tok)
      if (tok[0] == '/') return "line " + std::to_string(n) + ": face corner '" + tok + "' has no vertex index";
  }
  return {};
}

}  // namespace

std::string meshFileProblem(const std::filesystem::path& path, const std::string& ext) {
  if (ext != ".ply" && ext != ".off" && ext != ".obj" && ext != ".om") return {};
  std::error_code ec;
  const Bytes bytes = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (!in || ec) return "cannot open";
  if (ext == ".obj") return objProblem(in);
  if (ext == ".om") return omFileProblem(in, bytes);
  return ext == ".ply" ? plyProblem(in, bytes) : offProblem(in, bytes);
}

}  // namespace fc
