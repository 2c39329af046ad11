#include "ggk/solvers/continuous_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ggk/bases/peer_basis_spec.h"
#include "ggk/core/error.h"
#include "ggk/core/random.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using ::testing::HasSubstr;
using PointMatrix = ContinuousKernelBasis::PointMatrix;

ContinuousModel MakeModel(BasisType type, std::uint64_t seed) {
  Rng rng(seed);
  PointMatrix units(12, 2);
  for (Eigen::Index i = 0; i < units.size(); ++i) units.data()[i] = rng.UniformDouble() / 3.0;
  // A chain 0-1-...-9; units 10 and 11 are cut off (unreachable: null distances in the file).
  std::vector<int> from;
  std::vector<int> to;
  for (int u = 0; u + 1 < 10; ++u) {
    from.push_back(u);
    to.push_back(u + 1);
  }
  const Graph graph = BuildUnitGraph(units, from, to);
  std::vector<Arc> edges;
  for (int u = 0; u + 1 < 10; ++u)
    edges.push_back({static_cast<NodeId>(u), static_cast<NodeId>(u + 1),
                     (units.row(u) - units.row(u + 1)).norm()});
  const std::vector<int> centers = {0, 4, 9};
  auto basis = std::make_shared<const ContinuousKernelBasis>(
      type == BasisType::kGeodesicGaussian
          ? ContinuousKernelBasis::Geodesic(graph, units, centers, 0.3)
          : ContinuousKernelBasis::Ordinary(units, centers, 0.3));
  Eigen::VectorXd weights(9);
  for (int i = 0; i < 9; ++i) weights[i] = rng.UniformDouble() - 0.5;
  Discretization z;
  z.rows = 3;
  z.columns = 4;
  z.quantization_error = 0.125;
  z.topographic_error = 0.0625;
  return {std::move(basis), weights, {"up", "down", "stay"}, {"x", "y"}, edges, z, 0.9};
}

TEST(ContinuousModel, FileRoundTripGivesTheSameQValuesBitForBit) {
  testing::TemporaryFolder folder;
  for (BasisType type : {BasisType::kGeodesicGaussian, BasisType::kOrdinaryGaussian}) {
    const ContinuousModel model = MakeModel(type, 1);
    model.WriteFile(folder.File("m.json"));
    const ContinuousModel back = ContinuousModel::FromFile(folder.File("m.json"));
    EXPECT_EQ(back.weights(), model.weights());
    EXPECT_EQ(back.kernel_basis()->units(), model.kernel_basis()->units());
    EXPECT_EQ(back.kernel_basis()->center_distances(), model.kernel_basis()->center_distances());
    EXPECT_EQ(back.action_names(), model.action_names());
    EXPECT_EQ(back.discretization().topographic_error, 0.0625);
    Rng rng(2);
    PointMatrix states(500, 2);
    for (Eigen::Index i = 0; i < states.size(); ++i) states.data()[i] = rng.UniformDouble() / 3.0;
    EXPECT_EQ(back.QValues(states), model.QValues(states));
    // Writing the read model gives the same bytes.
    back.WriteFile(folder.File("n.json"));
    EXPECT_EQ(testing::ReadAll(folder.File("m.json")), testing::ReadAll(folder.File("n.json")));
    if (type == BasisType::kGeodesicGaussian) {
      EXPECT_THAT(testing::ReadAll(folder.File("m.json")), HasSubstr("null"));
    }
  }
}

// Every peer family: the file holds its spec and box, and reads back to the same Q-hat bit for bit
// (tile coding through its sparse features).
TEST(ContinuousModel, PeerBasisModelsRoundTripBitForBit) {
  testing::TemporaryFolder folder;
  StateBox box;
  box.low = Eigen::Vector2d(-1.2, -0.07);
  box.high = Eigen::Vector2d(0.5, 0.07);
  for (const char* spec : {"fourier:order=3,coupling=independent", "poly:degree=3",
                           "tiles:tilings=4,tiles=5x3,hash_size=64", "rbf-grid:grid=3,sigma=0.3"}) {
    std::shared_ptr<const ContinuousBasis> basis = PeerBasisSpec::Parse(spec).Create(box);
    Rng rng(7);
    Eigen::VectorXd weights(3 * basis->num_features());
    for (Eigen::Index i = 0; i < weights.size(); ++i) weights[i] = rng.UniformDouble() - 0.5;
    const ContinuousModel model(basis, weights, {"left", "none", "right"}, {"x", "v"}, {},
                                Discretization(), 0.95, Eigen::Vector2d(2.0, 1.0));
    model.WriteFile(folder.File("peer.json"));
    const ContinuousModel back = ContinuousModel::FromFile(folder.File("peer.json"));
    EXPECT_EQ(back.basis().Describe(), basis->Describe());
    EXPECT_EQ(back.kernel_basis(), nullptr);
    PointMatrix states(300, 2);
    for (Eigen::Index i = 0; i < states.rows(); ++i) {
      states(i, 0) = 2.0 * (-1.3 + 1.9 * rng.UniformDouble());
      states(i, 1) = -0.08 + 0.16 * rng.UniformDouble();
    }
    EXPECT_EQ(back.QValues(states), model.QValues(states)) << spec;
    // Q-hat is the features of s / scale times the weights (the oracle, by hand).
    PointMatrix divided = states;
    divided.col(0) /= 2.0;
    const Eigen::MatrixXd f = basis->Features(divided);
    const Eigen::Map<const Eigen::MatrixXd> w(weights.data(), 3, basis->num_features());
    EXPECT_LT((model.QValues(states) - f * w.transpose()).cwiseAbs().maxCoeff(), 1e-12) << spec;
    back.WriteFile(folder.File("again.json"));
    EXPECT_EQ(testing::ReadAll(folder.File("peer.json")),
              testing::ReadAll(folder.File("again.json")));
  }
  // A peer model with a kernel key, or a spec of another family, is a field error.
  const std::string good = testing::ReadAll(folder.File("peer.json"));
  std::string text = good;
  text.replace(text.find("\"gamma\""), 7, "\"sigma\": 1, \"gamma\"");
  try {
    ContinuousModel::FromFile(folder.Write("bad.json", text));
    ADD_FAILURE() << "a sigma in a peer model was accepted";
  } catch (const ParseError& e) {
    EXPECT_THAT(e.what(), HasSubstr("only for ggk and ogk models"));
  }
  text = good;
  text.replace(text.find("\"spec\": \"rbf-grid"), 17, "\"spec\": \"poly:degree=2\", \"x\": \"");
  EXPECT_THROW(ContinuousModel::FromFile(folder.Write("bad2.json", text)), ParseError);
}

// A user's own basis learns and answers Q-hat, but has no file form: refused by name.
class Linear final : public ContinuousBasis {
 public:
  std::string name() const override { return "mine"; }
  int dimension() const override { return 1; }
  int num_features() const override { return 2; }
  Eigen::MatrixXd Features(const PointMatrix& states, int) const override {
    CheckStates(states, "mine");
    Eigen::MatrixXd f(states.rows(), 2);
    f.col(0).setOnes();
    f.col(1) = states.col(0);
    return f;
  }
  std::string Describe() const override { return "mine"; }
};

TEST(ContinuousModel, AUsersOwnBasisAnswersButIsNotWritten) {
  testing::TemporaryFolder folder;
  const ContinuousModel model(std::make_shared<const Linear>(), Eigen::Vector2d(1.0, 2.0), {"a"},
                              {"x"}, {}, Discretization(), 0.9);
  PointMatrix s(1, 1);
  s << 3.0;
  EXPECT_EQ(model.QValues(s)(0, 0), 1.0 + 2.0 * 3.0);
  try {
    model.WriteFile(folder.File("mine.json"));
    ADD_FAILURE() << "written";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("'mine' has no file form"));
  }
}

TEST(ContinuousModel, AStateScaleDividesTheStatesAndRoundTrips) {
  testing::TemporaryFolder folder;
  const ContinuousModel plain = MakeModel(BasisType::kGeodesicGaussian, 3);
  const Eigen::Vector2d scale(2.0, 0.25);
  const ContinuousModel scaled(plain.basis_ptr(), plain.weights(), plain.action_names(),
                               plain.state_names(), plain.edges(), plain.discretization(),
                               plain.gamma(), scale);
  Rng rng(4);
  PointMatrix states(200, 2);
  for (Eigen::Index i = 0; i < states.size(); ++i) states.data()[i] = rng.UniformDouble();
  // The oracle: the unscaled model at s / scale, divided by hand.
  PointMatrix divided = states;
  divided.col(0) /= 2.0;
  divided.col(1) /= 0.25;
  EXPECT_EQ(scaled.QValues(states), plain.QValues(divided));
  scaled.WriteFile(folder.File("scaled.json"));
  const ContinuousModel back = ContinuousModel::FromFile(folder.File("scaled.json"));
  EXPECT_EQ(back.state_scale(), scale);
  EXPECT_EQ(back.QValues(states), scaled.QValues(states));
  // A model without a scale writes none and reads back with ones.
  plain.WriteFile(folder.File("plain.json"));
  EXPECT_EQ(ContinuousModel::FromFile(folder.File("plain.json")).state_scale(),
            Eigen::Vector2d::Ones());
  // In a file, a scale that is not positive is a field error.
  std::string text = testing::ReadAll(folder.File("scaled.json"));
  const std::size_t at = text.find("\"state_scale\": [2, 0.25]");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, std::string("\"state_scale\": [2, 0.25]").size(), "\"state_scale\": [2, 0]");
  try {
    ContinuousModel::FromFile(folder.Write("bad.json", text));
    ADD_FAILURE() << "a zero scale was accepted";
  } catch (const ParseError& e) {
    EXPECT_THAT(e.what(), HasSubstr("field 'state_scale'"));
  }
  // Zero or a wrong count is refused.
  EXPECT_THROW(ContinuousModel(plain.basis_ptr(), plain.weights(), plain.action_names(),
                               plain.state_names(), plain.edges(), plain.discretization(),
                               plain.gamma(), Eigen::Vector2d(1.0, 0.0)),
               InvalidArgument);
}

TEST(ContinuousModel, EveryBrokenRuleIsAFieldError) {
  testing::TemporaryFolder folder;
  MakeModel(BasisType::kGeodesicGaussian, 3).WriteFile(folder.File("m.json"));
  const std::string good = testing::ReadAll(folder.File("m.json"));
  const auto error = [&](const std::string& from, const std::string& to) -> std::string {
    // Replaces the first occurrence of `from` (std::regex trips GCC 12's -Wmaybe-uninitialized
    // in the sanitizer build).
    std::string text = good;
    const std::size_t at = text.find(from);
    if (at != std::string::npos) text.replace(at, from.size(), to);
    EXPECT_NE(text, good) << from;
    try {
      ContinuousModel::FromFile(folder.Write("bad.json", text));
    } catch (const ParseError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_THAT(error("\"ggk-continuous-model\"", "\"other\""), HasSubstr("field 'format'"));
  EXPECT_THAT(error("\"version\": 1", "\"version\": 2"), HasSubstr("field 'version'"));
  EXPECT_THAT(error("\"dimension\": 2", "\"dimension\": 3"), HasSubstr("state_names"));
  EXPECT_THAT(error("\"extension\": \"copy\"", "\"extension\": \"shift\""),
              HasSubstr("field 'extension'"));
  EXPECT_THAT(error("\"basis\": \"ggk\"", "\"basis\": \"gle\""), HasSubstr("field 'basis'"));
  EXPECT_THAT(error("\"centers\": [0", "\"centers\": [12"), HasSubstr("field 'centers[0]'"));
  EXPECT_THAT(error("\"sigma\": 0.3", "\"sigma\": -1"), HasSubstr("field 'sigma'"));
  EXPECT_THAT(error("\"gamma\": 0.9", "\"gamma\": 1"), HasSubstr("field 'gamma'"));
  EXPECT_THAT(error("\"rows\": 3", "\"rows\": 2"), HasSubstr("does not match the 12 units"));
  EXPECT_THAT(error("\"weights\": [\n    [", "\"weights\": [\n    [1, "),
              HasSubstr("field 'weights[0]': has 4 numbers, expected 3"));
  EXPECT_THAT(error("\"gamma\"", "\"gama\""), HasSubstr("gama"));
  EXPECT_THAT(error("\"edges\": [[0", "\"edges\": [[40"), HasSubstr("field 'edges[0][0]'"));
  EXPECT_THAT(error("\"distances\": [\n    [0", "\"distances\": [\n    [-1"),
              HasSubstr("field 'distances[0]': distance -1 is negative"));
  EXPECT_THAT(error("\"actions\": [\"up\"", "\"actions\": [\"u p\""), HasSubstr("actions[0]"));
}

}  // namespace
}  // namespace ggk
