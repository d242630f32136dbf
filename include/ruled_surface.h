// ruled_surface.h: the handbook's header for RuledSurface, now part of opengeom.h.
#pragma once
#include "opengeom.h"
