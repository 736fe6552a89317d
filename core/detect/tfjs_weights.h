#pragma once
// Reader for TensorFlow.js "layers/graph model" weight files: a JSON manifest listing each
// tensor's name, shape, dtype and (optional) quantisation, and the binary shard(s) holding
// their values back to back in manifest order. Used to load the face-api.js landmark
// network (landmark_net.h) without converting it: the shipped files are the npm originals.
//
// Quantised tensors (quantization.dtype uint8 or uint16, with scale and min) are expanded
// to float as value = q·scale + min, the rule tfjs itself applies when loading.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace fc {

struct TfjsTensor {
  std::vector<int> shape;     // tfjs order: conv filters [h, w, in, out], dense [in, out]
  std::vector<float> values;  // row-major in that shape
  size_t size() const { return values.size(); }
};

// Reads the manifest and its shards (paths relative to the manifest). Throws DetectError if a
// file is missing, the JSON is not a weights manifest, a dtype is unsupported, or the shards'
// total size does not match what the manifest declares.
std::map<std::string, TfjsTensor> readTfjsWeights(const std::filesystem::path& manifest);

}  // namespace fc
