// Must not compile: a leg of no LegIk family (hip Z-Z-Y: two parallel hip
// axes). The ctest entry leg_ik_refuses_unsupported_chain passes when the
// compiler's message names solve_ik (ik/leg_ik.hpp's static_assert).
#include "legkit/ik/leg_ik.hpp"

using namespace legkit;
using Unsupported = Chain<Revolute<Axis::Z>, Revolute<Axis::Z>, Revolute<Axis::Y>, Revolute<Axis::Y>, Revolute<Axis::Y>,
                          Revolute<Axis::X>, Fixed>;

int main() {
  LegIk<Unsupported, double> ik;
  (void)ik;
}
