#pragma once
// One generator per ModelNet40 class (private to scenes/src/cad/); cad_library.cpp lists them by name.
// Each draws one random instance of its class into the builder, upright, front towards -y, in
// roughly real-world proportions (the library normalises the size afterwards).
#include "cad/cad_kit.hpp"

namespace mapsim::cad {

using CadGenerator = void (*)(CadBuilder& b);

// furniture.cpp
void make_bed(CadBuilder& b);
void make_bench(CadBuilder& b);
void make_bookshelf(CadBuilder& b);
void make_chair(CadBuilder& b);
void make_desk(CadBuilder& b);
void make_dresser(CadBuilder& b);
void make_night_stand(CadBuilder& b);
void make_sofa(CadBuilder& b);
void make_stool(CadBuilder& b);
void make_table(CadBuilder& b);
void make_tv_stand(CadBuilder& b);
void make_wardrobe(CadBuilder& b);

// containers.cpp: mostly solids of revolution
void make_bathtub(CadBuilder& b);
void make_bottle(CadBuilder& b);
void make_bowl(CadBuilder& b);
void make_cone(CadBuilder& b);
void make_cup(CadBuilder& b);
void make_flower_pot(CadBuilder& b);
void make_lamp(CadBuilder& b);
void make_plant(CadBuilder& b);
void make_sink(CadBuilder& b);
void make_toilet(CadBuilder& b);
void make_vase(CadBuilder& b);

// electronics.cpp: devices and appliances
void make_keyboard(CadBuilder& b);
void make_laptop(CadBuilder& b);
void make_monitor(CadBuilder& b);
void make_radio(CadBuilder& b);
void make_range_hood(CadBuilder& b);
void make_xbox(CadBuilder& b);

// vehicles.cpp
void make_airplane(CadBuilder& b);
void make_car(CadBuilder& b);

// misc.cpp: architecture, instruments, people
void make_curtain(CadBuilder& b);
void make_door(CadBuilder& b);
void make_glass_box(CadBuilder& b);
void make_guitar(CadBuilder& b);
void make_mantel(CadBuilder& b);
void make_person(CadBuilder& b);
void make_piano(CadBuilder& b);
void make_stairs(CadBuilder& b);
void make_tent(CadBuilder& b);

}  // namespace mapsim::cad
