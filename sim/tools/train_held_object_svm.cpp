// handover-train-held-object-svm: trains HERB's held-object SVM (003 §III-B.2) on simulator
// samples and reports it the way 003's Table I does (with and without the height feature).
//
//   handover-train-held-object-svm --out resources/vision/held_object_svm.yml.gz
//                                  [--samples N] [--seed S]
//
// Each sample is one sensed Kinect frame of a person holding out one of the classes' objects
// (natural-giver with the object swapped) or an open empty hand (natural-receiver), under
// varied skin tones, light presets, seeds, camera distances and offsets, and moments of the
// hand's tremor. The features come from the engine's own chain (HerbHandPerception) fed by the
// simulator's noisy, lagging skeleton. The test set uses other world seeds than the training
// set. Training is deterministic for a seed. HERB_TRAIN_VERBOSE=1 says why views are skipped.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/vision/herb/held_object_classifier.h"
#include "engine/vision/herb/herb_perception.h"
#include "sim/scenario/scenario.h"
#include "sim/world/sim_skeleton.h"
#include "sim/world/sim_world.h"

using namespace handover;
using namespace handover::vision::herb;

namespace {

// Eight classes: seven objects of distinct colour and size (incl. the skin-coloured wooden
// block, hard against a bare hand, and one textured carton) and the empty hand.
const std::vector<std::string> kClasses = {std::string(kEmptyHandClass),
                                           "purple-box",
                                           "orange-can",
                                           "green-bottle",
                                           "wooden-block",
                                           "blue-mug",
                                           "juice-box",
                                           "white-pill-bottle"};
const Eigen::Vector3f kSkins[] = {{0.87f, 0.67f, 0.55f},
                                  {0.95f, 0.78f, 0.68f},
                                  {0.72f, 0.52f, 0.38f},
                                  {0.55f, 0.38f, 0.26f},
                                  {0.40f, 0.27f, 0.18f}};
const char* const kLights[] = {"normal", "warm", "cold"};
constexpr int kViewsPerScene = 6;

struct Samples {
  cv::Mat1f features;
  std::vector<int> labels;
  int failed = 0;
};

/// `scene_seed` picks the world's seed and the scene's look; views vary with `rng`.
void sampleScene(int label, std::uint64_t scene_seed, std::mt19937_64& rng, Samples& out) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  sim::Scenario scenario = sim::loadScenario(label == 0 ? "natural-receiver" : "natural-giver");
  if (label != 0)
    scenario.object = kClasses[static_cast<std::size_t>(label)];
  scenario.human.skin_rgb = kSkins[scene_seed % std::size(kSkins)];
  scenario.lighting = kLights[(scene_seed / std::size(kSkins)) % std::size(kLights)];
  sim::SimWorldOptions options;
  options.seed = scene_seed;
  sim::SimWorld world(scenario, options);
  Vector6d q = sim::ArmParams{}.home_q;  // fold the arm away, as the vision fixture does
  q[0] += std::numbers::pi;
  world.arm().resetJointPositions(q);
  sim::SimSkeletonParams skeleton_params;
  skeleton_params.seed = scene_seed;
  sim::SimSkeletonSource skeleton(world, skeleton_params);
  world.stepFor(2.0 + 0.5 * u(rng));

  HerbHandPerception perception;
  RgbdFrame frame;
  for (int k = 0; k < kViewsPerScene; ++k) {
    for (int i = 0; i < 4; ++i) {  // a little tremor between views, the tracker polled at 30 Hz
      world.stepFor(1.0 / 30.0);
      skeleton.latest(world.time_s());
    }
    const std::optional<Skeleton> s = skeleton.latest(world.time_s());
    if (!s) {
      ++out.failed;
      continue;
    }
    const Eigen::Vector3d palm = world.human().T_world_palm().translation();
    // Nearer than 0.4 m the Kinect has no depth; beyond ~0.85 m the camera would sit in the
    // folded arm (such views have no box and are skipped).
    const double distance = 0.5 + 0.35 * u(rng);
    const Eigen::Vector3d eye =
        palm + Eigen::Vector3d(-distance, -0.15 + 0.3 * u(rng), -0.05 + 0.25 * u(rng));
    const Eigen::Vector3d look =
        palm + Eigen::Vector3d(0.0, -0.06 + 0.12 * u(rng), -0.06 + 0.12 * u(rng));
    world.renderSensedFrom(opticalLookAt(eye, look), frame);
    const HerbHandObservation o = perception.observe(frame, s->right);
    if (!o.box.has_features) {
      // Views with no box: the camera inside the folded arm, the tracker's hand off the hand.
      if (std::getenv("HERB_TRAIN_VERBOSE") != nullptr)
        std::fprintf(stderr, "\n  no box: %s, camera at %.2f m: %s / %s\n",
                     kClasses[static_cast<std::size_t>(label)].c_str(), distance,
                     o.hand.reason.c_str(), o.box.reason.c_str());
      ++out.failed;
      continue;
    }
    cv::Mat1f row(1, kHeldObjectFeatures);
    std::copy(o.box.features.values.begin(), o.box.features.values.end(), row[0]);
    out.features.push_back(row);
    out.labels.push_back(label);
  }
}

Samples generate(int samples, std::uint64_t seed_base, std::mt19937_64& rng) {
  Samples out;
  const int classes = static_cast<int>(kClasses.size());
  const int scenes_per_class =
      std::max(1, (samples + classes * kViewsPerScene - 1) / (classes * kViewsPerScene));
  for (int s = 0; s < scenes_per_class; ++s) {
    for (int label = 0; label < classes; ++label)
      sampleScene(label, seed_base + static_cast<std::uint64_t>(s * classes + label), rng, out);
    std::fprintf(stderr, "\r  %d/%d scenes per class", s + 1, scenes_per_class);
  }
  std::fprintf(stderr, "\n");
  return out;
}

int usage() {
  std::fprintf(stderr,
               "usage: handover-train-held-object-svm --out FILE.yml.gz [--samples N] "
               "[--seed S]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path out;
  int samples = 2400;
  std::uint64_t seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc)
      return usage();
    if (a == "--out")
      out = argv[++i];
    else if (a == "--samples")
      samples = std::atoi(argv[++i]);
    else if (a == "--seed")
      seed = std::strtoull(argv[++i], nullptr, 10);
    else
      return usage();
  }
  if (out.empty() || samples < 2 * static_cast<int>(kClasses.size()))
    return usage();
  try {
    const auto t0 = std::chrono::steady_clock::now();
    std::mt19937_64 rng(seed);
    // World seeds: training from 100000·seed, testing from 100000·seed + 50000 (disjoint).
    std::fprintf(stderr, "training samples:\n");
    const Samples train = generate(samples, 100000 * seed, rng);
    std::fprintf(stderr, "test samples:\n");
    const Samples test = generate(std::max(samples / 3, 1), 100000 * seed + 50000, rng);
    const double gen_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("classes: ");
    for (const std::string& c : kClasses)
      std::printf("%s ", c.c_str());
    std::printf("\nsamples: %d train, %d test (%d + %d views without a box), %.0f s\n",
                train.features.rows, test.features.rows, train.failed, test.failed, gen_s);

    std::printf("\n%-22s %10s %9s %17s %20s %8s %8s\n", "Features", "Training", "Test",
                "Cross validation", "Prediction accuracy", "C", "gamma");
    HeldObjectClassifier with_height =
        HeldObjectClassifier::train(train.features, train.labels, kClasses, SvmTrainOptions{});
    for (const bool use_height : {false, true}) {
      SvmTrainOptions options;
      options.use_height = use_height;
      const HeldObjectClassifier c =
          use_height ? with_height
                     : HeldObjectClassifier::train(train.features, train.labels, kClasses, options);
      options.C = c.C();
      options.gamma = c.gamma();
      const double cv = HeldObjectClassifier::crossValidate(
          train.features, train.labels, static_cast<int>(kClasses.size()), options);
      std::printf("%-22s %10d %9d %16.2f%% %19.2f%% %8.3g %8.3g\n",
                  use_height ? "RGB (48) + Height (1)" : "RGB (48)", train.features.rows,
                  test.features.rows, 100.0 * cv, 100.0 * c.accuracy(test.features, test.labels),
                  c.C(), c.gamma());
    }
    // Where the model with height errs on the test set.
    std::printf("\nconfusion (rows: truth, columns: predicted), RGB + height:\n");
    const int n = static_cast<int>(kClasses.size());
    std::vector<int> confusion(static_cast<std::size_t>(n * n), 0);
    for (int i = 0; i < test.features.rows; ++i) {
      HeldObjectFeatures f;
      std::copy(test.features[i], test.features[i] + kHeldObjectFeatures, f.values.begin());
      const int p = with_height.predict(f).class_index;
      ++confusion[static_cast<std::size_t>(test.labels[static_cast<std::size_t>(i)] * n + p)];
    }
    for (int t = 0; t < n; ++t) {
      std::printf("%18s", kClasses[static_cast<std::size_t>(t)].c_str());
      for (int p = 0; p < n; ++p)
        std::printf(" %4d", confusion[static_cast<std::size_t>(t * n + p)]);
      std::printf("\n");
    }
    if (!out.parent_path().empty())
      std::filesystem::create_directories(out.parent_path());
    with_height.save(out);
    std::printf("\nsaved %s and %s\n", out.string().c_str(),
                HeldObjectClassifier::sidecarPath(out).string().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "handover-train-held-object-svm: %s\n", e.what());
    return 1;
  }
  return 0;
}
