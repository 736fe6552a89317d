#include "core/detect/tfjs_weights.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "core/detect/face_detector.h"

namespace fc {

namespace {

std::vector<unsigned char> readAll(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DetectError("tfjs weights: cannot read " + file.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

size_t bytesPerValue(const std::string& dtype) {
  if (dtype == "float32" || dtype == "int32") return 4;
  if (dtype == "uint16" || dtype == "float16") return 2;
  if (dtype == "uint8") return 1;
  throw DetectError("tfjs weights: unsupported dtype " + dtype);
}

}  // namespace

std::map<std::string, TfjsTensor> readTfjsWeights(const std::filesystem::path& manifest) {
  std::ifstream in(manifest);
  if (!in) throw DetectError("tfjs weights manifest not found: " + manifest.string());
  nlohmann::json groups;
  try {
    in >> groups;
  } catch (const nlohmann::json::exception& e) {
    throw DetectError("tfjs weights manifest is not JSON: " + manifest.string() + ": " + e.what());
  }
  if (!groups.is_array()) throw DetectError("tfjs weights manifest is not a list of groups: " + manifest.string());
  std::map<std::string, TfjsTensor> out;
  try {
    for (const auto& group : groups) {
      // A group's shards are one byte stream cut into files; the tensors run across them.
      std::vector<unsigned char> bytes;
      for (const auto& p : group.at("paths")) {
        const auto shard = readAll(manifest.parent_path() / p.get<std::string>());
        bytes.insert(bytes.end(), shard.begin(), shard.end());
      }
      size_t offset = 0;
      for (const auto& w : group.at("weights")) {
        TfjsTensor t;
        t.shape = w.at("shape").get<std::vector<int>>();
        size_t n = 1;
        for (int d : t.shape) {
          if (d < 0) throw DetectError("tfjs weights: negative dimension in " + manifest.string());
          n *= size_t(d);
        }
        const std::string dtype = w.at("dtype").get<std::string>();
        if (dtype != "float32") throw DetectError("tfjs weights: only float32 tensors are supported, got " + dtype);
        const bool quantised = w.contains("quantization");
        const std::string storedAs = quantised ? w["quantization"].at("dtype").get<std::string>() : dtype;
        if (storedAs == "float16") throw DetectError("tfjs weights: float16 quantisation is not supported");
        const size_t width = bytesPerValue(storedAs);
        if (offset + n * width > bytes.size())
          throw DetectError("tfjs weights: shard shorter than the manifest says: " + manifest.string());
        const unsigned char* src = bytes.data() + offset;
        t.values.resize(n);
        if (!quantised) {
          std::memcpy(t.values.data(), src, n * 4);  // little-endian, as tfjs writes and x86/ARM read
        } else {
          const double scale = w["quantization"].at("scale").get<double>();
          const double min = w["quantization"].at("min").get<double>();
          for (size_t i = 0; i < n; ++i) {
            const unsigned q = width == 1 ? src[i] : unsigned(src[2 * i] | (src[2 * i + 1] << 8));
            t.values[i] = float(q * scale + min);
          }
        }
        offset += n * width;
        out[w.at("name").get<std::string>()] = std::move(t);
      }
      if (offset != bytes.size())
        throw DetectError("tfjs weights: shard longer than the manifest says: " + manifest.string());
    }
  } catch (const nlohmann::json::exception& e) {
    throw DetectError("tfjs weights manifest lacks a field: " + manifest.string() + ": " + e.what());
  }
  return out;
}

}  // namespace fc
