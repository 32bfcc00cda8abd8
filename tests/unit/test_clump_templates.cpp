#include <catch2/catch.hpp>

#include "clump/clump_templates.h"

using namespace dem;

TEST_CASE("clump shapes are registered once as templates, wherever they stand in the scene", "[clump]") {
  const std::vector<ClumpSphere> grain{{{-0.001, 0.0, 0.0}, 0.002}, {{0.001, 0.0, 0.0}, 0.002}};
  const std::vector<ClumpSphere> other{{{0.0, 0.0, 0.0}, 0.003}};
  ClumpTemplates templates;
  const std::size_t first = templates.Register(grain, 0, 1000.0);
  CHECK(templates.Register(other, 0, 1000.0) != first);
  CHECK(templates.Register(grain, 0, 1000.0) == first);  // not only the consecutive repeats
  CHECK(templates.Register(grain, 1, 1000.0) != first);  // a shape of another material is another template
  std::vector<ClumpSphere> signedZero = grain;
  signedZero[0].offset.y = -0.0;  // compares equal to +0: one shape
  CHECK(templates.Register(signedZero, 0, 1000.0) == first);
  CHECK(templates.Count() == 3);
  const MassProperties props = UnionMassProperties(grain, 1000.0);
  CHECK(templates[first].props.mass == props.mass);
  CHECK(templates[first].props.inertia[1] == props.inertia[1]);
}

TEST_CASE("counting a scene's templates registers the same ones without their mass properties", "[clump]") {
  const std::vector<ClumpSphere> grain{{{-0.001, 0.0, 0.0}, 0.002}, {{0.001, 0.0, 0.0}, 0.002}};
  const std::vector<ClumpSphere> other{{{0.0, 0.0, 0.0}, 0.003}};
  ClumpTemplates counted, registered;
  for (const auto* shape : {&grain, &other, &grain, &grain}) {
    CHECK(counted.RegisterShape(*shape, 0) == registered.Register(*shape, 0, 1000.0));
  }
  CHECK(counted.Count() == 2);
  CHECK(counted.SphereCount() == 3);  // the table's rows: two of the grain, one of the other
  CHECK(registered.SphereCount() == 3);
  CHECK(counted[0].props.mass == 0.0);
  CHECK(registered[0].props.mass > 0.0);
}
