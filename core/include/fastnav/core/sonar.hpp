#pragma once
// The forward sonar model: what range a sonar returns in a known world grid. The simulator
// uses it to produce readings and the tests use it as ground truth for the inverse model.
#include "fastnav/core/geometry.hpp"
#include "fastnav/core/random.hpp"

namespace fastnav::core {

/// Sonar parameters. Defaults are those of the Pioneer 2DX's Polaroid-type transducers as
/// ARIA and MobileSim model them, at the paper's 10 cm cells.
struct SonarParams {
  float half_angle_rad = deg_to_rad(12.5F);  ///< half the beam cone (main lobe ~25 deg wide)
  float min_range_m = 0.10F;                 ///< closer echoes read as this
  float max_range_m = 5.0F;                  ///< nothing beyond is seen; no echo reads as this
  float noise_sigma_m = 0.02F;               ///< range noise (standard deviation) of an echo
  float dropout_probability = 0.0F;          ///< an echo is lost and the reading is max range
};

/// One reading. `echo` is false for a max-range reading: nothing was heard, which clears the
/// cone but must never mark an obstacle.
struct SonarReading {
  float range_m = 0.0F;
  bool echo = false;
};

/// Noise-free range: the nearest point of the nearest occupied (lethal) cell whose centre lies
/// inside the cone and within max range. Cells outside the map are empty.
/// Time: O(cells in the cone's bounding box), about (2 R / resolution)^2 / 4 for a narrow
/// beam; 5 m at 10 cm: at most ~1,000 cells. Allocates nothing.
SonarReading cast_sonar(const GridView& world, const GridFrame& frame, const Pose2& sensor,
                        const SonarParams& params) noexcept;

/// cast_sonar with the noise, the dropouts and the range limits of `params`, drawn from `rng`
/// (deterministic for a seed). O(cast_sonar); allocates nothing.
SonarReading simulate_sonar(const GridView& world, const GridFrame& frame, const Pose2& sensor,
                            const SonarParams& params, Random& rng) noexcept;

}  // namespace fastnav::core
