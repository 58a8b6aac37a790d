// valsalva.valve: the thesis cases as Lua tables, read from their one declaration (valve/cases.hpp).
#include <cmath>

#include "app/lua_internal.hpp"
#include "valve/cases.hpp"

namespace valsalva::lua {
namespace {

void set_string(lua_State* L, const char* key, const std::string& v) {
  lua_pushlstring(L, v.data(), v.size());
  lua_setfield(L, -2, key);
}

/// A figure the thesis gives none of (NaN) is left out, so a script reads nil.
void set_number(lua_State* L, const char* key, double v) {
  if (std::isnan(v)) return;
  push_number(L, v);
  lua_setfield(L, -2, key);
}

// valsalva.valve.cases() -> {{name =, title =, label =, c1 =, ...}, ...} in thesis order; a new table
// per call, so a script that edits its copy changes nobody else's.
int l_cases(lua_State* L) {
  const auto& cases = valve::valve_cases();
  lua_createtable(L, static_cast<int>(cases.size()), 0);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const valve::ValveCase& c = cases[i];
    lua_createtable(L, 0, 16);
    set_string(L, "name", c.name);
    set_string(L, "title", c.title);
    set_string(L, "label", c.label);
    set_number(L, "c1", c.c1);
    set_number(L, "thickness", c.thickness);
    set_number(L, "density", c.density);
    set_string(L, "thickness_source", c.thickness_source);
    set_number(L, "goa_max_cm2", c.goa_max_cm2);
    set_number(L, "t_goa_max_s", c.t_goa_max_s);
    set_number(L, "t_closure_s", c.t_closure_s);
    set_number(L, "regurgitant_cm2", c.regurgitant_cm2);
    set_number(L, "et_ms", c.et_ms);
    set_number(L, "rvot_ms", c.rvot_ms);
    set_number(L, "rvct_ms", c.rvct_ms);
    set_string(L, "figures_source", c.figures_source);
    set_number(L, "dt2ms", c.dt2ms);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  return 1;
}

}  // namespace

void open_valve(lua_State* L) {
  lua_newtable(L);
  const luaL_Reg fns[] = {{"cases", l_cases}, {nullptr, nullptr}};
  luaL_setfuncs(L, fns, 0);
  lua_setfield(L, -2, "valve");
}

}  // namespace valsalva::lua
