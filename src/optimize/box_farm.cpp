#include "optimize/box_farm.h"

namespace pbound {

namespace {
BoxFarm* g_farm = nullptr;
}

void evaluate_box(BoxEvaluation& box, TightEvaluator& ev) {
  box.enclosure = ev.enclose(box.lo, box.hi, &box.at_mid);
  if (!ev.last_smear(box.smear)) box.smear.clear();
}

BoxFarm* box_farm() { return g_farm; }
void set_box_farm(BoxFarm* farm) { g_farm = farm; }

}  // namespace pbound
