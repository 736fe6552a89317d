#pragma once
// A smooth shading field for the template registration (issue 16, the lighting case).
//
// The paper's registration compares the frame with the template after one global gain and
// offset. A light that swings across the face does not change the face's brightness by one
// factor: for a Lambertian surface the shading is albedo · (ambient + l·n), linear in the
// surface normal n (until it turns away from the light). So the ratio of the frame's grey
// level to the template's at a point is close to a linear function of that point's normal
// in the camera frame, g(n) = c0 + c1·nx + c2·ny + c3·nz. This fits that field and returns
// it normalised to a weighted mean of 1, so the registration divides the frame's samples by
// it and keeps its moment-matched global gain/offset (which does not shrink when the frame
// and template are still misaligned, as a least-squares gain would).
//
// Written by hand: it is a 5-unknown weighted least squares over the registration's own
// samples (Eigen solves it); no library models shading on a head tracker's template.

#include <Eigen/Core>

#include <vector>

namespace fc {

struct ShadingFieldOptions {
  // 3 on the training faces (raster, 640×480; basis 0 / 3 / 4): lighting 3.04 / 1.10 / 1.13°
  // (frames tracked > 10° wrong 69 / 0 / 0), yaw 1.03 / 0.78 / 0.77, combined 1.02 / 0.76 / 0.76,
  // yaw ±60° 1.24 / 0.92 / 0.89, occluder70 0.30 / 0.23 / 0.24 (silent 4 / 0 / 0): docs/population.md.
  int basis = 3;             // 0: none (the paper's global gain); 3: {1, nx, ny}; 4: {1, nx, ny, nz}
  double minField = 0.33;    // the fitted field is clamped to [minField, 1/minField] of its mean
  int robustPasses = 2;      // Tukey-reweighted refits on the fit's own residual (0: plain least squares)
  int minSamples = 60;       // fewer weighted samples: no field (returns all ones)
};

// frame, templ: grey levels of the same n surface points (frame sampled at the current pose);
// normals: their n camera-frame unit normals; weight: n robust weights (empty
// = 1). Model: frame_k ≈ g(n_k) · templ_k, g in the basis, fitted by weighted least squares
// (the global offset is left to the registration's moment matching). Returns n field values with weighted mean 1 (all 1 when the fit is not
// possible: too few points, degenerate normals, a field that is not positive).
std::vector<float> fitShadingField(const std::vector<float>& frame, const std::vector<float>& templ,
                                   const std::vector<Eigen::Vector3f>& normals,
                                   const std::vector<float>& weight, const ShadingFieldOptions& opt);

}  // namespace fc
