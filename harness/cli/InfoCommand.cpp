#include <algorithm>
#include <cstdio>
#include <vector>
#include <nlohmann/json.hpp>

#include "validation/DigitisationCheck.h"
#include "events/Error.h"
#include "events/EventFile.h"
#include "events/ReferenceClustering.h"
#include "events/SuperPixel.h"
#include "harness/cli/Commands.h"
#include "harness/ResultsWriter.h"
#include "reco/Clustering.h"

namespace velobench::cli {

namespace {
constexpr int kClusterSizeBins = 8;  // sizes 1..7, then 8 and more
}

void addInfoCommand(CLI::App& app, Common& common) {
  struct Options {
    std::string input;
    bool json = false;
    std::size_t maxEvents = 0;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("info", "Summarise an event file: events, clusters, SPs, banks, truth, digitisation round trip");
  cmd->add_option("input", opt->input, "Event file (.vpev, .mdf, velopix .json or folder)")->required()->check(CLI::ExistingPath);
  cmd->add_flag("--json", opt->json, "Print JSON instead of text");
  cmd->add_option("--max-events", opt->maxEvents, "Read at most this many events (0: all)")->check(CLI::Range(0.0, 1e9));
  cmd->callback([opt, &common] {
    // The events are clustered in the frame their positions were made in: the nominal geometry
    // moved by the file's sensor offsets (zero for raw data).
    SensorOffsetMap offsets;
    std::string note;
    const auto events = loadEvents(opt->input, common.geometryPath, opt->maxEvents, &offsets, &note);
    printInputNote(note);
    const auto nominal = VeloGeometry::load(common.geometryPath);
    const auto geometry = nominal.withSensorOffsets(offsets);
    std::uint64_t clusters = 0, sps = 0, banks = 0, withTruth = 0, withLinks = 0, particles = 0, refClusters = 0, refPixels = 0;
    std::uint64_t isolated = 0, bankErrors = 0;
    // sizeHistogram[k]: reference clusters of k pixels, the last bin holds every larger one.
    std::vector<std::uint64_t> sizeHistogram(kClusterSizeBins + 1, 0);
    DigitisationCheck check, nominalCheck;
    nlohmann::json found = nlohmann::json::array();
    ClusteringWorkspace workspace;
    for (const auto& ev : events) {
      sps += ev.banks.superPixelCount();
      banks += ev.banks.bankCount();
      for (int s = 0; s < kNumSensors; ++s) {
        const auto b = ev.banks.bank(s);
        for (std::size_t k = 1; k < b.size() && k <= b[0]; ++k) isolated += spIsolated(b[k]);
      }
      const auto ref = referenceClusters(ev.banks, geometry);
      refClusters += ref.size();
      for (const auto& rc : ref) {
        refPixels += rc.pixelCount;
        ++sizeHistogram[std::min<std::uint32_t>(rc.pixelCount, kClusterSizeBins)];
      }
      const auto fast = clusterEvent(kernelSet(defaultBackend().selected), ev.banks, geometry, workspace);
      found.push_back(fast.clusters);
      bankErrors += fast.errors.total();
      if (ev.hasTruth) {
        ++withTruth;
        clusters += ev.truth.clusters.size();
        particles += ev.truth.particles.size();
        if (!ev.truth.pixelLinks.empty()) {
          ++withLinks;
          check.addEvent(ev, geometry);
          nominalCheck.addEvent(ev, nominal);
        }
      } else {
        clusters += ref.size();
      }
    }
    const double ppc = refClusters ? double(refPixels) / double(refClusters) : 0.0;
    nlohmann::json j;
    j["file"] = opt->input;
    j["events"] = events.size();
    j["clusters"] = clusters;
    j["clusters_source"] = withTruth == events.size() && !events.empty() ? "truth" : "reference clustering";
    j["clusters_found"] = found;
    j["bank_errors"] = bankErrors;
    j["super_pixels"] = sps;
    j["isolated_super_pixels"] = isolated;
    j["banks"] = banks;
    j["truth"] = withTruth > 0;
    j["events_with_truth"] = withTruth;
    j["particles"] = particles;
    j["pixels_per_cluster_mean"] = ppc;
    j["pixels_per_cluster_histogram"] = std::vector<std::uint64_t>(sizeHistogram.begin() + 1, sizeHistogram.end());
    const ResidualSummary residual = summarise(check.residualsUm);
    const ResidualSummary inPlane = summarise(check.inPlaneResidualsUm);
    const auto gridOffset = withLinks ? check.inputGridOffset() : DigitisationCheck::GridOffset{};
    const ResidualSummary digitiserResidual = summarise(gridOffset.residualsUm);
    const ResidualSummary nominalResidual = summarise(nominalCheck.residualsUm);
    const double fileOffsetMax = check.largestOffsetUm(offsets);
    if (withLinks) {
      j["digitisation"] = {{"events", withLinks},
                           {"mc_clusters", check.mcClusters},
                           {"clusters_recovered_fraction", check.recoveredFraction()},
                           {"position_residual_um", {{"rms", residual.rms}, {"p99", residual.p99}, {"max", residual.max}}},
                           {"position_residual_in_plane_um", {{"rms", inPlane.rms}, {"p99", inPlane.p99}, {"max", inPlane.max}}},
                           {"input_grid_offset_max_um", gridOffset.maxSensorOffsetUm},
                           {"position_residual_without_input_offset_um",
                            {{"rms", digitiserResidual.rms}, {"p99", digitiserResidual.p99}, {"max", digitiserResidual.max}}},
                           {"sensor_offsets_max_um", fileOffsetMax},
                           {"position_residual_nominal_geometry_um",
                            {{"rms", nominalResidual.rms}, {"p99", nominalResidual.p99}, {"max", nominalResidual.max}}},
                           {"pixels_per_cluster_mean", check.pixelsPerCluster()}};
    }
    if (opt->json) {
      std::printf("%s\n", j.dump(2).c_str());
      return;
    }
    const double n = events.empty() ? 1.0 : double(events.size());
    std::printf("%s\n", opt->input.c_str());
    std::printf("  events           %zu (%llu with truth)\n", events.size(), (unsigned long long)withTruth);
    std::printf("  clusters         %llu (%.1f per event, %s)\n", (unsigned long long)clusters, clusters / n, j["clusters_source"].get<std::string>().c_str());
    std::printf("  super pixels     %llu (%.1f per event, %.1f%% isolated)\n", (unsigned long long)sps, sps / n, sps ? 100.0 * isolated / sps : 0.0);
    std::printf("  raw banks        %llu (%.1f per event), bank errors %llu\n", (unsigned long long)banks, banks / n, (unsigned long long)bankErrors);
    std::printf("  pixels/cluster   %.3f (reference clustering of the banks); by size 1..%d+:", ppc, kClusterSizeBins);
    for (int k = 1; k <= kClusterSizeBins; ++k) std::printf(" %.1f%%", refClusters ? 100.0 * double(sizeHistogram[k]) / double(refClusters) : 0.0);
    std::printf("\n");
    if (withTruth) std::printf("  MC particles     %llu (%.1f per event)\n", (unsigned long long)particles, particles / n);
    if (withLinks) {
      std::printf("  digitisation     %.3f%% of %llu MC clusters recovered as exactly one cluster\n", 100.0 * check.recoveredFraction(),
                  (unsigned long long)check.mcClusters);
      std::printf("                   position residual rms %.3f um, p99 %.3f um, max %.3f um (the input's frame: this\n",
                  residual.rms, residual.p99, residual.max);
      std::printf("                   geometry with the file's sensor offsets, up to %.3f um; on the nominal geometry\n", fileOffsetMax);
      std::printf("                   rms %.3f um, p99 %.3f um, max %.3f um)\n", nominalResidual.rms, nominalResidual.p99, nominalResidual.max);
      std::printf("                   in the sensor plane rms %.3f um, p99 %.3f um, max %.3f um\n", inPlane.rms, inPlane.p99, inPlane.max);
      std::printf("                   of which an offset left between the input and that frame's pixel grid, up to %.3f um\n",
                  gridOffset.maxSensorOffsetUm);
      std::printf("                   (a fitted affine map per sensor); without it rms %.3f um, p99 %.3f um, max %.3f um\n",
                  digitiserResidual.rms, digitiserResidual.p99, digitiserResidual.max);
    }
  });
}

}  // namespace velobench::cli
