#include <catch2/catch.hpp>

#include "fastnav/host_sim/model/world.hpp"

using namespace fastnav;
using host_sim::World;

TEST_CASE("room: lethal walls on the outer ring - free inside", "[world]") {
  const World w = World::room(8.0F, 6.0F, 0.1F);
  REQUIRE(w.grid().width() == 80);
  REQUIRE(w.grid().height() == 60);
  CHECK(w.grid().at({0, 10}) == core::cost::lethal);
  CHECK(w.grid().at({79, 10}) == core::cost::lethal);
  CHECK(w.grid().at({10, 0}) == core::cost::lethal);
  CHECK(w.grid().at({10, 59}) == core::cost::lethal);
  CHECK(w.grid().at({40, 30}) == core::cost::free_space);
  CHECK(w.centre_m().isApprox(core::Vec2{4.0F, 3.0F}));
  CHECK(w.size_m().isApprox(core::Vec2{8.0F, 6.0F}));
}

TEST_CASE("disc contact: touches a wall only when it overlaps the wall's cells", "[world]") {
  const World w = World::room(8.0F, 6.0F, 0.1F);  // wall cells x in [0, 0.1)
  CHECK(w.disc_free({4.0F, 3.0F}, 0.25F));
  CHECK(w.disc_free({0.36F, 3.0F}, 0.25F));
  const host_sim::Contact c = w.disc_contact({0.34F, 3.0F}, 0.25F);
  REQUIRE(c.hit);
  CHECK(c.nearest.x() == Approx(0.1F));
  CHECK(c.nearest.y() == Approx(3.0F));
  // Outside the grid counts as lethal, however far.
  CHECK_FALSE(w.disc_free({-50.0F, 3.0F}, 0.25F));
  CHECK_FALSE(w.disc_free({1e9F, 3.0F}, 0.25F));
}
