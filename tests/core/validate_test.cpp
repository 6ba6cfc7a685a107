// validate(Model): every check reports an InputError naming the file
// ("<model>" for a model built in code), the JSON pointer of the offending
// member and what was expected; every bundled case passes.
#include "wrenchcert/validate.h"

#include "wrenchcert/case_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

using namespace wrenchcert;

namespace {

const Rational q14(1, 4);

// The seed example (docs/theory.md, cases/seed/seed_force_controlled.json)
// built by hand, as a library user would: square of half-side 1, centre of
// mass and reference point at the origin, weight 1 along -y (so gravity's
// wrench is (0, -1, 0)), M = I, mu = 1/4 cones n +- mu t written out.
Model seed_by_hand() {
  Model m;
  m.name = "seed by hand";
  m.dimension = 2;
  m.wrench_dim = 3;
  m.center_of_mass = {0, 0};
  m.reference_point = {0, 0};
  m.gravity_direction = {0, -1};
  m.weight = 1;
  m.inertia = RMat::identity(3);
  m.known_wrenches.push_back({"gravity", {0, -1, 0}});
  auto contact = [](std::string name, ContactKind kind, RVec p, RVec n, RVec t) {
    Contact c;
    c.name = std::move(name);
    c.kind = kind;
    c.position = std::move(p);
    c.normal = n;
    c.mu = q14;
    c.edges = 2;
    c.edge_vectors = {n + q14 * t, n - q14 * t};
    return c;
  };
  m.contacts.push_back(contact("floor", ContactKind::environment, {0, -1}, {0, 1}, {1, 0}));
  m.contacts.push_back(contact("wall", ContactKind::environment, {-1, 0}, {1, 0}, {0, 1}));
  Contact robot = contact("robot", ContactKind::force_controlled, {1, Rational(1, 2)}, {-1, 0}, {0, 1});
  robot.jacobian = RMat::identity(2);
  robot.torque = {Rational(-3, 10), 0};
  m.contacts.push_back(std::move(robot));
  return m;
}

// A matrix-mode model: W0 = [e1, -e1, e2] (3 x 3 here), W = I, no geometry.
Model matrix_by_hand() {
  Model m;
  m.matrix_mode = true;
  m.wrench_dim = 3;
  m.matrix_W0 = RMat(3, 3);
  m.matrix_W0(0, 0) = 1;
  m.matrix_W0(0, 1) = -1;
  m.matrix_W0(1, 2) = 1;
  m.matrix_W = RMat::identity(3);
  m.known_wrenches.push_back({"Q_known", {0, 0, -1}});
  m.inertia = RMat::identity(3);
  return m;
}

RMat mat3(std::initializer_list<Rational> entries) {
  RMat m(3, 3);
  std::copy(entries.begin(), entries.end(), m.data.begin());
  return m;
}

// validate(m) throws an InputError at `pointer` whose text contains `expected`.
void expect_error(const Model& m, const std::string& pointer, const std::string& expected) {
  try {
    validate(m);
    ADD_FAILURE() << "no error; expected one at " << pointer;
  } catch (const InputError& e) {
    EXPECT_EQ(e.json_path(), pointer) << e.what();
    EXPECT_NE(e.expected().find(expected), std::string::npos) << "message: " << e.expected();
  }
}

Model with(Model m, const std::function<void(Model&)>& change) {
  change(m);
  return m;
}

}  // namespace

TEST(Validate, HandBuiltModelsPass) {
  EXPECT_NO_THROW(validate(seed_by_hand()));
  EXPECT_NO_THROW(validate(matrix_by_hand()));
}

// The hand-built seed is the parsed seed: same gravity wrench, same edges,
// same force-control data (so the checks below test what parse_case makes).
TEST(Validate, HandBuiltSeedMatchesTheParsedSeed) {
  Model parsed = load_case(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/seed/seed_force_controlled.json");
  Model hand = seed_by_hand();
  ASSERT_EQ(parsed.known_wrenches.size(), 1u);
  EXPECT_EQ(parsed.known_wrenches[0].wrench, hand.known_wrenches[0].wrench);
  ASSERT_EQ(parsed.contacts.size(), hand.contacts.size());
  for (std::size_t i = 0; i < hand.contacts.size(); ++i) {
    const Contact &p = parsed.contacts[i], &h = hand.contacts[i];
    EXPECT_EQ(p.name, h.name);
    EXPECT_EQ(p.position, h.position);
    EXPECT_EQ(p.normal, h.normal);
    std::vector<RVec> pe = p.edge_vectors, he = h.edge_vectors;
    std::sort(pe.begin(), pe.end());
    std::sort(he.begin(), he.end());
    EXPECT_EQ(pe, he) << h.name;
    EXPECT_EQ(p.jacobian, h.jacobian);
    EXPECT_EQ(p.torque, h.torque);
  }
}

TEST(Validate, EveryBundledCasePasses) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(WRENCHCERT_SOURCE_DIR) / "cases"))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path().string());
  ASSERT_GE(files.size(), 20u);  // cases/ holds some 30 cases: the walk found them
  bool saw_matrix = false, saw_spatial = false, saw_force = false;
  for (const auto& f : files) {
    Model m = load_case(f);
    saw_matrix |= m.matrix_mode;
    saw_spatial |= m.dimension == 3;
    for (const auto& c : m.contacts) saw_force |= c.kind == ContactKind::force_controlled;
    EXPECT_NO_THROW(validate(m)) << f;
  }
  EXPECT_TRUE(saw_matrix && saw_spatial && saw_force);  // each mode is covered
}

TEST(Validate, NamesTheSourceOrModel) {
  Model m = with(seed_by_hand(), [](Model& m) { m.contacts[2].normal = {0, 0}; });
  try {
    validate(m);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "<model>");
    EXPECT_EQ(std::string(e.what()), "<model>: at /contacts/2/normal: expected a nonzero normal vector (pointing into the object)");
  }
  m.source = "robot_cell.json";
  try {
    validate(m);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "robot_cell.json");
  }
}

TEST(Validate, DimensionAndWrenchDim) {
  expect_error(with(seed_by_hand(), [](Model& m) { m.dimension = 0; }), "/dimension", "expected 2 (planar) or 3 (spatial), got 0");
  expect_error(with(seed_by_hand(), [](Model& m) { m.dimension = 4; }), "/dimension", "got 4");
  expect_error(with(seed_by_hand(), [](Model& m) { m.wrench_dim = 6; }), "/wrench_dim", "expected 3");
}

TEST(Validate, ObjectVectorLengths) {
  expect_error(with(seed_by_hand(), [](Model& m) { m.center_of_mass = {0, 0, 0}; }), "/center_of_mass", "of 2 numbers, got 3");
  expect_error(with(seed_by_hand(), [](Model& m) { m.reference_point = {}; }), "/reference_point", "of 2 numbers, got 0");
  expect_error(with(seed_by_hand(), [](Model& m) { m.gravity_direction = {-1}; }), "/gravity_direction", "of 2 numbers");
  expect_error(with(seed_by_hand(), [](Model& m) { m.gravity_direction = {0, 0}; }), "/gravity_direction", "nonzero");
  expect_error(with(seed_by_hand(), [](Model& m) { m.known_wrenches.push_back({"push", {1, 0}}); }),
               "/known_wrenches/1/wrench", "of 3 numbers, got 2");
}

// Gravity is known_wrenches[0] (parse_case puts it there); the weight alone adds nothing.
TEST(Validate, WeightNeedsItsGravityWrench) {
  expect_error(with(seed_by_hand(), [](Model& m) { m.weight = -1; }), "/weight", ">= 0");
  expect_error(with(seed_by_hand(), [](Model& m) { m.known_wrenches.clear(); }), "/known_wrenches/0/wrench", "gravity wrench");
  expect_error(with(seed_by_hand(), [](Model& m) { m.weight = 2; }), "/known_wrenches/0/wrench", "weight is 2");
  // |(1, 1)| = sqrt 2 is irrational: the weight vector would not be exact.
  expect_error(with(seed_by_hand(), [](Model& m) { m.gravity_direction = {1, 1}; }), "/gravity_direction", "rational length");
  // Weight 1 along (0, -2): force (0, -1) at the origin, the same wrench: fine.
  EXPECT_NO_THROW(validate(with(seed_by_hand(), [](Model& m) { m.gravity_direction = {0, -2}; })));
  // Centre of mass at (1, 0) with O at the origin: moment 1 * -1 = -1.
  EXPECT_NO_THROW(validate(with(seed_by_hand(), [](Model& m) {
    m.center_of_mass = {1, 0};
    m.known_wrenches[0].wrench = {0, -1, -1};
  })));
  // Weightless: no gravity wrench needed.
  EXPECT_NO_THROW(validate(with(seed_by_hand(), [](Model& m) {
    m.weight = 0;
    m.known_wrenches.clear();
  })));
}

TEST(Validate, ContactVectors) {
  expect_error(with(seed_by_hand(), [](Model& m) { m.contacts[1].position = {-1, 0, 0}; }), "/contacts/1/position", "of 2 numbers, got 3");
  expect_error(with(seed_by_hand(), [](Model& m) { m.contacts[2].normal = {-1}; }), "/contacts/2/normal", "of 2 numbers, got 1");
  expect_error(with(seed_by_hand(), [](Model& m) { m.contacts[0].normal = {0, 0}; }), "/contacts/0/normal", "nonzero normal");
}

TEST(Validate, Friction) {
  expect_error(with(seed_by_hand(), [](Model& m) { m.contacts[0].mu = Rational(-1, 4); }), "/contacts/0/mu", "mu >= 0, got -1/4");
  // parse_case sets mu = -1 for explicit edge vectors: mu is not used then.
  EXPECT_NO_THROW(validate(with(seed_by_hand(), [](Model& m) {
    m.contacts[0].mu = -1;
    m.contacts[0].explicit_edges = true;
  })));
  expect_error(with(seed_by_hand(), [](Model& m) { m.contacts[0].edge_vectors.clear(); }), "/contacts/0/edge_vectors", "at least one edge vector");
  expect_error(with(seed_by_hand(), [](Model& m) { m.contacts[1].edge_vectors[1] = {1, 0, 0}; }), "/contacts/1/edge_vectors/1",
               "of 2 numbers, got 3");
  // (1, -1) . (0, 1) = -1: the floor would pull.
  expect_error(with(seed_by_hand(), [](Model& m) { m.contacts[0].edge_vectors[1] = {1, -1}; }), "/contacts/0/edge_vectors/1",
               "positive component along the normal");
  // Tangential only: (1, 0) . (0, 1) = 0 is not a push either.
  expect_error(with(seed_by_hand(), [](Model& m) { m.contacts[0].edge_vectors[0] = {1, 0}; }), "/contacts/0/edge_vectors/0",
               "positive component");
}

TEST(Validate, ForceControl) {
  expect_error(with(seed_by_hand(), [](Model& m) { m.contacts[2].jacobian = RMat::identity(3); }), "/contacts/2/jacobian",
               "of 2 x k (k >= 1), got 3 x 3");
  expect_error(with(seed_by_hand(), [](Model& m) { m.contacts[2].jacobian = RMat(); }), "/contacts/2/jacobian", "got 0 x 0");
  expect_error(with(seed_by_hand(), [](Model& m) { m.contacts[2].torque = {1}; }), "/contacts/2/torque",
               "of 2 numbers, got 1");
  // A one-joint jacobian (2 x 1) needs one torque.
  EXPECT_NO_THROW(validate(with(seed_by_hand(), [](Model& m) {
    m.contacts[2].jacobian = RMat(2, 1);
    m.contacts[2].jacobian(0, 0) = 1;
    m.contacts[2].torque = {Rational(-3, 10)};
  })));
  expect_error(with(seed_by_hand(), [](Model& m) { m.contacts[2].jacobian.data.pop_back(); }), "/contacts/2/jacobian",
               "4 stored entries, got 3");
  expect_error(with(seed_by_hand(), [](Model& m) { m.contacts[0].jacobian = RMat::identity(2); }), "/contacts/0/jacobian",
               "only force_controlled contacts");
  expect_error(with(seed_by_hand(), [](Model& m) { m.contacts[1].torque = {0, 0}; }), "/contacts/1/torque",
               "only force_controlled contacts");
}

TEST(Validate, UniqueContactNames) {
  expect_error(with(seed_by_hand(), [](Model& m) { m.contacts[2].name = "floor"; }), "/contacts/2/name", "\"floor\" repeats");
}

TEST(Validate, InertiaShapeAndSymmetry) {
  expect_error(with(seed_by_hand(), [](Model& m) { m.inertia = RMat::identity(2); }), "/inertia", "of 3 x 3, got 2 x 2");
  expect_error(with(seed_by_hand(), [](Model& m) { m.inertia = RMat(); }), "/inertia", "got 0 x 0");
  expect_error(with(seed_by_hand(), [](Model& m) { m.inertia = mat3({2, 1, 0, 0, 2, 0, 0, 0, 2}); }), "/inertia",
               "symmetric");
}

// Pivots of M = L D L^T worked by hand.
TEST(Validate, InertiaPositiveDefiniteExactly) {
  // [[2,-1,0],[-1,2,-1],[0,-1,2]]: pivots 2, 3/2, 4/3 > 0.
  EXPECT_NO_THROW(validate(with(seed_by_hand(), [](Model& m) { m.inertia = mat3({2, -1, 0, -1, 2, -1, 0, -1, 2}); })));
  // [[1,2,0],[2,1,0],[0,0,1]]: pivot 1 = 1 - 4 = -3.
  expect_error(with(seed_by_hand(), [](Model& m) { m.inertia = mat3({1, 2, 0, 2, 1, 0, 0, 0, 1}); }), "/inertia",
               "pivot 1 of M = L D L^T is <= 0");
  // [[1,1,1],[1,2,1],[1,1,1]]: pivots 1, 1, 0 (singular, positive semidefinite).
  expect_error(with(seed_by_hand(), [](Model& m) { m.inertia = mat3({1, 1, 1, 1, 2, 1, 1, 1, 1}); }), "/inertia",
               "pivot 2 of M = L D L^T is <= 0");
  // A pivot of 10^-30 is still positive: decided exactly, no tolerance.
  Rational tiny(Integer(1), Integer("1000000000000000000000000000000"));
  EXPECT_NO_THROW(validate(with(seed_by_hand(), [&](Model& m) { m.inertia = mat3({1, 1, 0, 1, 1 + tiny, 0, 0, 0, 1}); })));
  expect_error(with(seed_by_hand(), [&](Model& m) { m.inertia = mat3({1, 1, 0, 1, 1 - tiny, 0, 0, 0, 1}); }), "/inertia",
               "pivot 1");
  expect_error(with(seed_by_hand(), [](Model& m) { m.inertia = mat3({0, 0, 0, 0, 1, 0, 0, 0, 1}); }), "/inertia", "pivot 0");
}

TEST(Validate, InertiaFactor) {
  // M = diag(4, 1, 9), K = diag(2, 1, 3): K^T K = M.
  Model good = with(seed_by_hand(), [](Model& m) {
    m.inertia = mat3({4, 0, 0, 0, 1, 0, 0, 0, 9});
    m.inertia_factor = mat3({2, 0, 0, 0, 1, 0, 0, 0, 3});
  });
  EXPECT_NO_THROW(validate(good));
  // -K works as well: (-K)^T (-K) = M.
  EXPECT_NO_THROW(validate(with(good, [](Model& m) { m.inertia_factor = mat3({-2, 0, 0, 0, 1, 0, 0, 0, 3}); })));
  expect_error(with(good, [](Model& m) { m.inertia_factor = RMat::identity(3); }), "/inertia_factor", "K^T K equal to the inertia M");
  expect_error(with(good, [](Model& m) { m.inertia_factor = RMat::identity(2); }), "/inertia_factor", "of 3 x 3, got 2 x 2");
}

TEST(Validate, MatrixMode) {
  expect_error(with(matrix_by_hand(), [](Model& m) { m.matrix_W0 = RMat(); }), "/matrix_W0", "1 to 64 rows");
  expect_error(with(matrix_by_hand(), [](Model& m) { m.matrix_W0 = RMat(3, 0); }), "/matrix_W0", "of 3 x k (k >= 1), got 3 x 0");
  expect_error(with(matrix_by_hand(), [](Model& m) { m.matrix_W0.data.push_back(1); }), "/matrix_W0", "9 stored entries, got 10");
  expect_error(with(matrix_by_hand(), [](Model& m) { m.wrench_dim = 6; }), "/wrench_dim", "expected 3 (the row count of matrix_W0)");
  expect_error(with(matrix_by_hand(), [](Model& m) { m.matrix_W = RMat::identity(2); }), "/matrix_W", "of 3 x k (k >= 1), got 2 x 2");
  expect_error(with(matrix_by_hand(), [](Model& m) { m.known_wrenches[0].wrench = {0, 0}; }), "/known_wrenches/0/wrench",
               "of 3 numbers, got 2");
  expect_error(with(matrix_by_hand(), [](Model& m) { m.inertia = RMat::identity(6); }), "/inertia", "of 3 x 3, got 6 x 6");
  expect_error(with(matrix_by_hand(), [](Model& m) { m.dimension = 2; }), "/dimension", "takes no geometry");
  expect_error(with(matrix_by_hand(), [](Model& m) { m.contacts = seed_by_hand().contacts; }), "/contacts", "takes no geometry");
  expect_error(with(matrix_by_hand(), [](Model& m) { m.center_of_mass = {0, 0}; }), "/center_of_mass", "takes no geometry");
  // W0 without W is a valid matrix-mode model (internal force only).
  EXPECT_NO_THROW(validate(with(matrix_by_hand(), [](Model& m) { m.matrix_W.reset(); })));
  // Matrix data on a geometry model would be silently ignored.
  expect_error(with(seed_by_hand(), [](Model& m) { m.matrix_W0 = RMat::identity(3); }), "/matrix_W0", "only matrix-mode models");
  expect_error(with(seed_by_hand(), [](Model& m) { m.matrix_W = RMat::identity(3); }), "/matrix_W", "only matrix-mode models");
}
