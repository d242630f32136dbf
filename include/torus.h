// torus.h: the handbook's header for Torus, now part of opengeom.h.
#pragma once
#include "opengeom.h"
