// dodecahedron.h: the handbook's header for RegDodecahedron, now part of opengeom.h.
#pragma once
#include "opengeom.h"
