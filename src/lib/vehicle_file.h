/* vehicle_file.h — read a vehsim vehicle file from C (library vehsim_lua).
 *
 * Vehicle files (vehicles/demo4x4.lua, docs/reference.md) are Lua chunks that
 * return a table. This function reads one exactly as vs.vehicle.load does in
 * Lua: a private Lua state runs the file in vehsim's sandbox (math, string,
 * table and vs.characteristic only), vehsim/vehicle.lua checks and completes
 * it, and the core validates the result. The caller needs no Lua of its own.
 *
 *   cc prog.c $(pkg-config --cflags --libs vehsim-lua)
 *
 * The Lua modules are looked up beside the installed library
 * (<libdir>/../share/lua/5.4 in a standard install), then in the source tree
 * the library was built from. Reentrant: each call uses its own Lua state. */
#ifndef VEHSIM_VEHICLE_FILE_H
#define VEHSIM_VEHICLE_FILE_H

#include "error.h"
#include "vehicle.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Load the vehicle file at path into *out. On failure *out is untouched and
 * err holds one line, e.g. "vehicles/x.lua:12: axles[2].spring: missing
 * (required)": VS_ERR_IO when the file or vehsim's Lua modules cannot be
 * read, VS_ERR_MEMORY, VS_ERR_INPUT for everything the file gets wrong. */
vs_status vehsim_load_vehicle_file(const char *path, vs_vehicle *out, vs_error *err);

#ifdef __cplusplus
}
#endif

#endif
