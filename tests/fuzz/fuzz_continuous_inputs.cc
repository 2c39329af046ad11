// Fuzz harness: the continuous pipeline's input files, each input tried as a continuous sample
// CSV, a states CSV (ggk policy --states), a model JSON and a Khepera arena. Inputs that parse are
// written back and must read to the same samples or to a model with the same Q-hat; anything else
// must be a ggk::Error.

#include <cstdint>

#include "fuzz_target.h"
#include "ggk/bases/state_box.h"
#include "ggk/core/continuous_sample_set.h"
#include "ggk/core/error.h"
#include "ggk/domains/khepera_arena.h"
#include "ggk/solvers/continuous_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ggk::fuzz::WriteScratch(data, size, ".in");
  try {
    const ggk::ContinuousSampleSet samples = ggk::ContinuousSampleSet::ReadCsv(path);
    const std::string copy = ggk::fuzz::ScratchPath("copy.csv");
    samples.WriteCsv(copy);
    FUZZ_CHECK(ggk::ContinuousSampleSet::ReadCsv(copy, samples.num_actions()) == samples);
  } catch (const ggk::Error&) {
  }
  try {
    // As many components as the first line has fields.
    int d = 1;
    for (std::size_t i = 0; i < size && data[i] != '\n'; ++i) d += data[i] == ',';
    if (d <= ggk::ContinuousSampleSet::kMaxDimension) {
      const ggk::ContinuousSampleSet::StateMatrix states =
          ggk::ContinuousSampleSet::ReadStatesCsv(path, d);
      FUZZ_CHECK(states.rows() >= 1 && states.cols() == d);
      FUZZ_CHECK(states.cwiseAbs().maxCoeff() <= ggk::ContinuousSampleSet::kMaxCoordinate);
    }
  } catch (const ggk::Error&) {
  }
  try {
    const ggk::ContinuousModel model = ggk::ContinuousModel::FromFile(path);
    const std::string copy = ggk::fuzz::ScratchPath("copy.json");
    model.WriteFile(copy);
    const ggk::ContinuousModel back = ggk::ContinuousModel::FromFile(copy);
    // Q-hat at the units themselves and at the origin.
    ggk::ContinuousBasis::PointMatrix states;
    if (const ggk::ContinuousKernelBasis* kernels = model.kernel_basis()) {
      states = kernels->units();
    } else {
      const ggk::StateBox& box = *model.basis().scaling_box();
      states.resize(2, box.dimension());
      states.row(0) = box.low.transpose().cwiseProduct(model.state_scale().transpose());
      states.row(1) = box.high.transpose().cwiseProduct(model.state_scale().transpose());
    }
    const Eigen::MatrixXd a = model.QValues(states);
    const Eigen::MatrixXd b = back.QValues(states);
    FUZZ_CHECK(a.rows() == b.rows() && a.cols() == b.cols());
    for (Eigen::Index i = 0; i < a.size(); ++i) {
      FUZZ_CHECK(a.data()[i] == b.data()[i] ||
                 (a.data()[i] != a.data()[i] && b.data()[i] != b.data()[i]));
    }
  } catch (const ggk::Error&) {
  }
  try {
    const ggk::KheperaArena arena = ggk::KheperaArena::FromFile(path, 27.5);
    FUZZ_CHECK(arena.width() > 0 && arena.height() > 0);
    if (arena.has_start())
      FUZZ_CHECK(!arena.DiscCollides({arena.start().x, arena.start().y}, 27.5));
  } catch (const ggk::Error&) {
  }
  return 0;
}
