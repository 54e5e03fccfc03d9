#include "rled/framework/diagram_builder.h"
#include "rled/framework/primitives/constant_source.h"
#include "rled/framework/primitives/gain.h"
#include "rled/framework/simulator.h"
#include <iostream>

// Uses rled through its installed headers and CMake package only; prints 6.
int main() {
  rled::DiagramBuilder b("outside");
  auto* c = b.AddSystem<rled::ConstantSource>("c", 2.0);
  auto* g = b.AddSystem<rled::Gain>("g", 3.0, 1);
  b.Connect(*c, *g);
  b.ExportOutput(g->get_output_port());
  auto d = b.Build();
  auto ctx = d->CreateDefaultContext();
  std::cout << d->get_output_port(0).Eval(*ctx)[0] << "\n";
}
