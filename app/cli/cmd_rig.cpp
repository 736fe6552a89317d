// `facecloner rig ...`: build, inspect, re-width and apply rigs (core/rig) from the shell.
#include "app/cli/args.h"
#include "app/cli/command.h"
#include "core/features/feature_points.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/mesh/save_avatar_mesh.h"
#include "core/rig/check_rig.h"
#include "core/rig/recommended_settings.h"
#include "core/rig/mesh_hash.h"
#include "core/rig/rbf_deformer.h"
#include "core/rig/rig_error.h"
#include "core/rig/rig_io.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/update_rig.h"
#ifdef FC_HAVE_AUTORIG
#include "core/autorig/auto_place.h"
#endif

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace fc::cli {
namespace {

const char* kUsage =
    "usage: facecloner rig init <mesh> [--landmarks <file> | --auto] [-o <rig.json>] [--rule <rule>] [--sigma <s>]\n"
    "                           [--influence <r>] [--seed <n>] [--pin-centres] [--no-eyelids]\n"
    "       facecloner rig widths <rig.json> [--rule <rule>] [--sigma <s>] [--set <cluster>=<s>,...]\n"
    "                           [--clear-overrides] [--influence <r>] [--recluster] [-o <out.json>]\n"
    "       facecloner rig deform <rig.json> --displacements <file.json> -o <out.obj>\n"
    "       facecloner rig info <rig.json>\n\n"
    "init     correspondences from the mesh's landmarks.json (or --landmarks), K-means clusters\n"
    "         around them and a width per cluster; writes the rig to -o (stdout if absent or '-').\n"
    "         Without a landmarks.json (or with --auto) the points are placed automatically: the\n"
    "         avatar is rendered from several views, the face and its landmarks are found in each\n"
    "         and cast onto the mesh (docs/autorig.md). Each point is printed with its confidence;\n"
    "         points the views disagree on are left out and named.\n"
    "widths   recompute the widths with another rule, or set manual per-cluster widths (--set\n"
    "         mouth_corner_left=7.5,3=6: a feature name, MPEG-4 id or cluster index); rewrites the\n"
    "         rig in place unless -o is given. --recluster re-runs K-means first.\n"
    "deform   move the feature points by the displacements ({\"<feature>\": [dx, dy, dz], ...}, mesh\n"
    "         units; features not listed stay put) and write the deformed mesh.\n"
    "info     describe a rig and check it against its mesh.\n\n"
    "rules: mahalanobis, mahalanobis-length, mahalanobis-anisotropic, constant, average-distance,\n"
    "       distribution (see docs/width-rules.md). Defaults: --rule constant, --sigma 0.09 × and\n"
    "       --influence 0.2 × the distance between the outer eye corners (measured best; see there).\n";

WidthRule ruleArg(const Args& a, WidthRule fallback) {
  auto v = a.value("--rule");
  if (!v) return fallback;
  auto r = parseWidthRule(*v);
  if (!r || *r == WidthRule::Manual) throw UsageError("unknown width rule '" + *v + "'");
  return *r;
}

void output(const Rig& rig, const std::string& out) {
  if (out.empty() || out == "-")
    std::cout << rigToText(rig);
  else
    writeRig(rig, out);
}

int parseCluster(const Rig& rig, const std::string& key) {
  if (auto f = findFeaturePoint(key)) {
    for (int k = 0; k < rig.featureCount(); ++k)
      if (rig.correspondences[size_t(k)].feature == *f) return k;
    throw UsageError("the rig has no correspondence for '" + key + "'");
  }
  try {
    size_t used = 0;
    const int k = std::stoi(key, &used);
    if (used == key.size() && k >= 0 && k < rig.featureCount()) return k;
  } catch (const std::exception&) {
  }
  throw UsageError("'" + key + "' is neither a feature point of the rig nor a cluster index 0.." +
                   std::to_string(rig.featureCount() - 1));
}

// Bad option values are usage errors (exit 2), found before any file is read.
void checkOptionValues(const Args& a) {
  ruleArg(a, WidthRule::Constant);
  for (const char* o : {"--sigma", "--influence", "--seed"}) a.number(o, 0);
  if (auto set = a.value("--set")) {
    std::stringstream ss(*set);
    std::string item;
    while (std::getline(ss, item, ','))
      if (item.find('=') == std::string::npos) throw UsageError("--set expects <cluster>=<sigma>, got '" + item + "'");
  }
}

// Auto-placement (core/autorig), reported on stderr point by point (stdout may carry the rig).
std::vector<Correspondence> autoCorrespondences(const AvatarMesh& mesh, bool eyelids) {
#ifdef FC_HAVE_AUTORIG
  AutoPlaceOptions o;
  o.eyelids = eyelids;
  const AutoPlacement p = autoPlaceCorrespondences(mesh, o);
  std::cerr << std::fixed << std::setprecision(2);
  if (!p.error.empty()) {
    std::cerr << "auto-placement: detector scores of the axis views:";
    for (const auto& [name, score] : p.facingScores) std::cerr << " " << name << " " << score;
    std::cerr << "\n";
    std::cerr.unsetf(std::ios::floatfield);
    throw std::runtime_error("auto-placement: " + p.error);
  }
  std::cerr << "auto-placement: facing " << p.orientation.facingName() << " (detector score " << p.facingScore
            << "; axis views";
  for (const auto& [name, score] : p.facingScores) std::cerr << " " << name << " " << score;
  std::cerr << "), face found in " << p.viewsWithFace << " views\n";
  for (const PlacedPoint& pt : p.points) {
    const auto& def = extendedFeaturePoints()[size_t(pt.feature)];
    char line[200];
    if (pt.vertex >= 0)
      std::snprintf(line, sizeof line, "  %-5s %-24s vertex %7d  confidence %.2f  views %d%s\n", def.mpeg4Id, def.name,
                    pt.vertex, pt.confidence, pt.views, pt.lowConfidence ? "  LOW: check it" : "");
    else
      std::snprintf(line, sizeof line, "  %-5s %-24s unassigned (%s)\n", def.mpeg4Id, def.name, pt.reason.c_str());
    std::cerr << line;
  }
  std::cerr << "auto-placement: " << p.assignedCount() << " of " << p.points.size() << " points placed\n";
  std::cerr.unsetf(std::ios::floatfield);
  auto corr = p.correspondences();
  if (corr.empty()) throw std::runtime_error("auto-placement placed no point");
  return corr;
#else
  (void)mesh, (void)eyelids;
  throw std::runtime_error("no landmarks file, and this build has no auto-placement (core/autorig)");
#endif
}

int runInit(const Args& a) {
  if (a.positional().size() != 2) throw UsageError("rig init takes one mesh file");
  checkOptionValues(a);
  const std::filesystem::path meshPath = a.positional()[1];
  const std::string out = a.valueOr("-o", a.valueOr("--output", ""));
  const AvatarMesh mesh = loadAvatarMesh(meshPath);
  const std::filesystem::path lm = a.value("--landmarks") ? std::filesystem::path(*a.value("--landmarks"))
                                                          : landmarksPathFor(meshPath);
  if (a.has("--auto") && a.value("--landmarks")) throw UsageError("--auto and --landmarks exclude each other");
  const bool automatic = a.has("--auto") || (!a.value("--landmarks") && !std::filesystem::exists(lm));
  auto corr = automatic ? autoCorrespondences(mesh, !a.has("--no-eyelids"))
                        : seedCorrespondences(mesh.vertexCount(), lm, !a.has("--no-eyelids"));
  const Positions rest = mesh.positions();

  Rig rig;
  const std::filesystem::path rigFile = out.empty() || out == "-" ? std::filesystem::path("rig.json") : std::filesystem::path(out);
  rig.mesh = MeshReference{rigMeshPathFor(meshPath, rigFile), meshHash(mesh), mesh.vertexCount()};
  rig.correspondences = std::move(corr);
  applyRecommendedSettings(rig, rest);
  rig.clustering.influenceRadius = a.number("--influence", rig.clustering.influenceRadius);
  if (rig.clustering.influenceRadius < 0) throw UsageError("--influence must not be negative");
  rig.clustering.pinCentres = a.has("--pin-centres");
  const double seed = a.number("--seed", 1);
  if (seed < 0 || seed != double(std::uint64_t(seed))) throw UsageError("--seed expects a non-negative integer");
  rig.clustering.seed = std::uint64_t(seed);
  rig.widthRule = ruleArg(a, rig.widthRule);
  rig.widthOptions.constantSigma = a.number("--sigma", rig.widthOptions.constantSigma);
  if (!(rig.widthOptions.constantSigma > 0)) throw UsageError("--sigma must be positive");
  reclusterRig(rig, rest);
  RbfDeformer(rest, rigBasis(rig, rest), rig.rbf);  // refuse to write a rig whose RBF cannot be solved
  output(rig, out);
  if (!out.empty() && out != "-")
    std::cerr << "rig: " << rig.featureCount() << " feature points, rule " << widthRuleName(rig.widthRule)
              << ", written to " << out << "\n";
  return kExitOk;
}

int runWidths(const Args& a) {
  if (a.positional().size() != 2) throw UsageError("rig widths takes one rig file");
  checkOptionValues(a);
  const std::filesystem::path rigPath = a.positional()[1];
  Rig rig = readRig(rigPath);
  const AvatarMesh mesh = loadRigMesh(rig, rigPath);
  const Positions rest = mesh.positions();
  rig.widthRule = ruleArg(a, rig.widthRule);
  if (a.value("--sigma")) {
    rig.widthOptions.constantSigma = a.number("--sigma", 0);
    if (!(rig.widthOptions.constantSigma > 0)) throw UsageError("--sigma must be positive");
  }
  if (a.value("--influence")) {
    rig.clustering.influenceRadius = a.number("--influence", 0);
    if (rig.clustering.influenceRadius < 0) throw UsageError("--influence must not be negative");
  }
  if (a.has("--recluster") || a.value("--influence")) {
    reclusterRig(rig, rest);
  } else {
    recomputeWidths(rig, rest);
  }
  if (a.has("--clear-overrides")) rig.overrides.clear();
  if (auto set = a.value("--set")) {
    std::stringstream ss(*set);
    std::string item;
    while (std::getline(ss, item, ',')) {
      const auto eq = item.find('=');
      if (eq == std::string::npos) throw UsageError("--set expects <cluster>=<sigma>, got '" + item + "'");
      const int k = parseCluster(rig, item.substr(0, eq));
      double s = 0;
      try {
        size_t used = 0;
        s = std::stod(item.substr(eq + 1), &used);
        if (used != item.size() - eq - 1) throw std::invalid_argument(item);
      } catch (const std::exception&) {
        throw UsageError("--set: '" + item.substr(eq + 1) + "' is not a number");
      }
      if (!(s > 0)) throw UsageError("--set: widths must be positive");
      rig.overrides[k] = s;
    }
  }
  RbfDeformer(rest, rigBasis(rig, rest), rig.rbf);  // throws if the new widths make it unsolvable
  const std::string out = a.valueOr("-o", a.valueOr("--output", rigPath.string()));
  if (out != rigPath.string() && out != "-") {
    rig.mesh.path = rigMeshPathFor(resolveRigMeshPath(rig, rigPath), out);
  }
  output(rig, out);
  return kExitOk;
}

FeatureDisplacements readDisplacements(const Rig& rig, const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw RigError("", "cannot open displacements file", file.string());
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw RigError("", std::string("not valid JSON: ") + e.what(), file.string());
  }
  if (j.is_object() && j.contains("displacements")) j = j["displacements"];
  if (!j.is_object()) throw RigError("(top level)", "expected an object {\"<feature>\": [dx, dy, dz]}", file.string());
  FeatureDisplacements d = FeatureDisplacements::Zero(rig.featureCount(), 3);
  for (const auto& [key, v] : j.items()) {
    const auto f = findFeaturePoint(key);
    if (!f) throw RigError(key, "unknown feature point", file.string());
    int k = -1;
    for (int i = 0; i < rig.featureCount(); ++i)
      if (rig.correspondences[size_t(i)].feature == *f) k = i;
    if (k < 0) throw RigError(key, "the rig has no correspondence for this feature point", file.string());
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      throw RigError(key, "expected [dx, dy, dz] (three numbers)", file.string());
    d.row(k) << v[0].get<double>(), v[1].get<double>(), v[2].get<double>();
  }
  return d;
}

int runDeform(const Args& a) {
  if (a.positional().size() != 2) throw UsageError("rig deform takes one rig file");
  const auto disp = a.value("--displacements");
  const std::string out = a.valueOr("-o", a.valueOr("--output", ""));
  if (!disp) throw UsageError("--displacements <file.json> is required");
  if (out.empty()) throw UsageError("-o <out mesh> is required");
  const std::filesystem::path rigPath = a.positional()[1];
  const Rig rig = readRig(rigPath);
  AvatarMesh mesh = loadRigMesh(rig, rigPath);
  const FeatureDisplacements d = readDisplacements(rig, *disp);
  const Positions rest = mesh.positions();
  const RbfDeformer def(rest, rigBasis(rig, rest), rig.rbf);
  const Positions moved = def.deform(d);
  mesh.setPositions(moved);
  saveAvatarMesh(mesh, out);
  const double maxMove = (moved - rest).rowwise().norm().maxCoeff();
  std::cerr << "deformed " << mesh.vertexCount() << " vertices (largest move " << std::setprecision(3) << maxMove
            << "), written to " << out << "\n";
  return kExitOk;
}

int runInfo(const Args& a) {
  if (a.positional().size() != 2) throw UsageError("rig info takes one rig file");
  const std::filesystem::path rigPath = a.positional()[1];
  const Rig rig = readRig(rigPath);
  std::cout << "rig:        " << rigPath.string() << " (format version " << Rig::kFormatVersion << ")\n"
            << "mesh:       " << rig.mesh.path << " (" << rig.mesh.vertexCount << " vertices, " << rig.mesh.hash << ")\n";
  std::optional<Positions> rest;
  try {
    rest = loadRigMesh(rig, rigPath).positions();
    std::cout << "mesh check: OK, the mesh file matches\n";
  } catch (const std::exception& e) {
    std::cout << "mesh check: FAILED: " << e.what() << "\n";
  }
  std::cout << "width rule: " << widthRuleName(rig.widthRule) << " (constant σ " << rig.widthOptions.constantSigma
            << ")\n"
            << "clusters:   K-means, " << (rig.clustering.pinCentres ? "centres pinned" : "free centres")
            << ", region of influence "
            << (rig.clustering.influenceRadius > 0 ? std::to_string(rig.clustering.influenceRadius) : std::string("unlimited"))
            << ", seed " << rig.clustering.seed << "\n"
            << "rbf:        polynomial degree " << rig.rbf.polynomialDegree << ", condition limit "
            << rig.rbf.conditionLimit;
  if (rest) {
    try {
      std::cout << ", condition number " << RbfDeformer(*rest, rigBasis(rig, *rest), rig.rbf).conditionNumber();
    } catch (const std::exception& e) {
      std::cout << "\n            " << e.what();
    }
  }
  std::cout << "\n\n";
  std::vector<int> sizes(size_t(rig.featureCount()), 0);
  int outside = 0;
  for (int l : rig.labels()) (l >= 0 ? sizes[size_t(l)] : outside) += 1;
  std::printf("  %-2s %-5s %-24s %6s %9s %9s  %s\n", "k", "mpeg4", "feature", "vertex", "vertices", "sigma", "rule");
  for (int k = 0; k < rig.featureCount(); ++k) {
    const auto& c = rig.correspondences[size_t(k)];
    const auto& def = extendedFeaturePoints()[size_t(c.feature)];
    std::printf("  %-2d %-5s %-24s %6d %9d %9.3f  %s\n", k, def.mpeg4Id, def.name, c.vertex, sizes[size_t(k)],
                rig.effectiveSigma(k), widthRuleName(rig.effectiveRule(k)));
  }
  std::printf("  vertices outside every cluster: %d\n", outside);
  return kExitOk;
}

int runRig(const std::vector<std::string>& argv) {
  Args a(argv, {"-o", "--output", "--landmarks", "--rule", "--sigma", "--influence", "--seed", "--set", "--displacements"},
         {"--pin-centres", "--no-eyelids", "--recluster", "--clear-overrides", "--auto"});
  if (a.positional().empty()) throw UsageError("expected init, widths, deform or info");
  const std::string sub = a.positional()[0];
  if (sub == "init") return runInit(a);
  if (sub == "widths") return runWidths(a);
  if (sub == "deform") return runDeform(a);
  if (sub == "info") return runInfo(a);
  throw UsageError("unknown rig command '" + sub + "' (expected init, widths, deform or info)");
}

RegisterCommand reg{{"rig", "build, inspect and apply face rigs (feature points, clusters, RBF widths)", kUsage, runRig}};

}  // namespace
}  // namespace fc::cli
