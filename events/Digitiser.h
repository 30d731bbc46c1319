#pragma once
// Digitiser: turns the MC clusters of an imported event into VELO-PIX raw banks with the real
// geometry. Each cluster becomes a connected set of pixels whose binary centroid (the LHCb
// cluster position formula, see VeloGeometry) gives back its position: the JSON positions are
// themselves centroids of a few pixels, so every pixel count n whose 1/n grid reproduces the
// position is a candidate, each with a compact shape of n pixels with the needed column and row
// sums (mod n). Among the candidates the one real clusters make most likely is taken (the size
// distribution of real VELO clusters, with diagonal-only shapes rare), so that a 2x2 cluster at a
// half-pixel position comes back as four pixels, not as a diagonal pair. Pixels are packed into
// SPs with the isolation flag, and every pixel keeps a truth link to its MC cluster. Where the
// clusters have times (the Upgrade 2 sample), each pixel takes its cluster's and each SP the
// earliest of its pixels' (RawBanks::spTime).
// The importer (importVelopixEvents) digitises twice: the Upgrade 1 JSON positions sit off this
// geometry's grid by up to 2 um per sensor, so the second pass runs on the geometry moved by that
// offset (VeloGeometry::withSensorOffsets), fitted on the first pass's round trip
// (DigitisationCheck), and chooses pixels on the grid the positions were made on.
#include <array>
#include <cstdint>
#include <vector>

#include "events/Event.h"
#include "events/Geometry.h"

namespace velobench {

struct DigitiserOptions {
  int maxPixelsPerCluster = 8;
  // In-plane distance within which a pixel count "reproduces" a position. The JSON positions are
  // rounded to 1 um in each global coordinate (up to 0.7 um in the plane); their per-sensor
  // offset from the nominal geometry's grid (up to about 2 um) is removed by digitising on the
  // geometry moved by it.
  float positionToleranceMm = 0.0012f;
  // Real VELO raw data, data/minbias_2018_10events.mdf (20085 clusters, 2.005 pixels each):
  // the fraction of clusters of 1, 2, ..., 7 and 8 or more pixels (`velobench info` prints it),
  // and the fraction of each size whose pixels touch only through a corner somewhere (charge
  // sharing crosses pixel edges, so such shapes are rare among small clusters).
  std::array<float, 8> sizeFrequency{0.4602f, 0.3609f, 0.0993f, 0.0397f, 0.0124f, 0.0090f, 0.0041f, 0.0144f};
  std::array<float, 8> diagonalFraction{0.f, 0.0124f, 0.0341f, 0.0640f, 0.164f, 0.194f, 0.366f, 0.438f};
};

struct DigitiserStats {
  std::size_t clusters = 0;
  std::size_t outsideSensors = 0;     // no sensor of the module holds the cluster
  std::int64_t firstOutside = -1;     // the first such cluster of the last event digitised, or -1
  std::size_t pixels = 0;
  std::size_t pixelCollisions = 0;    // pixels claimed by two MC clusters
  std::size_t superPixels = 0;
  std::size_t isolatedSuperPixels = 0;
};

class Digitiser {
public:
  explicit Digitiser(const VeloGeometry& geometry, DigitiserOptions options = {});

  // Fills ev.banks and ev.truth.pixelLinks from ev.truth.clusters; the truth positions stay as
  // they are.
  void digitise(Event& ev, DigitiserStats* stats = nullptr) const;

  // The sensor of `module` whose plane and area hold the global point, or -1.
  int findSensor(int module, Point3 global) const;

  using Shape = std::vector<std::array<int, 2>>;  // (column, row) offsets
  // A compact connected shape of n pixels whose column and row sums are congruent to
  // (a, b) mod n, or nullptr when none exists. Edge-connected shapes come before diagonal ones.
  const Shape* shapeFor(int n, int a, int b) const;

private:
  int shapeIndex(int n, int a, int b) const;  // into m_shapeStore, -1 when none
  // How likely real clusters make a stored shape of n pixels (options' size frequency, weights).
  float shapeWeight(int n, int index) const;

  const VeloGeometry& m_geometry;
  DigitiserOptions m_options;
  // m_shapes[n][a * n + b]: index into m_shapeStore, -1 when none.
  std::vector<std::vector<int>> m_shapes;
  std::vector<Shape> m_shapeStore;
  std::vector<bool> m_shapeNeedsDiagonal;
};

}  // namespace velobench
