// opengeom.h: everything a handbook-style scene uses, under the handbook's names.
// A scene file includes it first; scene wrappers include it before the scene's namespace,
// so the scene's own #include "opengeom.h" is then a no-op.
#pragma once

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

// core
#include "og/core/color.h"
#include "og/core/complex.h"
#include "og/core/error.h"
#include "og/core/function.h"
#include "og/core/p2d.h"
#include "og/core/p3d.h"
#include "og/core/polynomial.h"
#include "og/core/pulsing_real.h"
#include "og/core/rand_num.h"
#include "og/core/real.h"
#include "og/core/v2d.h"
#include "og/core/v3d.h"
// draw
#include "og/draw/style.h"
// geometry in the plane
#include "og/geo2d/circ2d.h"
#include "og/geo2d/class_curve2d.h"
#include "og/geo2d/complex_poly2d.h"
#include "og/geo2d/conic.h"
#include "og/geo2d/drawing2d.h"
#include "og/geo2d/fill.h"
#include "og/geo2d/function_curve2d.h"
#include "og/geo2d/implicit_curve2d.h"
#include "og/geo2d/koch_fractal.h"
#include "og/geo2d/l2d.h"
#include "og/geo2d/o2d.h"
#include "og/geo2d/param_curve2d.h"
#include "og/geo2d/path_curve2d.h"
#include "og/geo2d/pixel_canvas.h"
#include "og/geo2d/poly2d.h"
#include "og/geo2d/rect2d.h"
#include "og/geo2d/reg_poly2d.h"
#include "og/geo2d/sector2d.h"
#include "og/geo2d/str_l2d.h"
#include "og/geo2d/texture_map.h"
// geometry in space
#include "og/geo3d/associated_curve3d.h"
#include "og/geo3d/box.h"
#include "og/geo3d/cad3_data.h"
#include "og/geo3d/conic3d.h"
#include "og/geo3d/cubic_spline3d.h"
#include "og/geo3d/drawing3d.h"
#include "og/geo3d/l3d.h"
#include "og/geo3d/o3d.h"
#include "og/geo3d/param_curve3d.h"
#include "og/geo3d/param_surface.h"
#include "og/geo3d/path_curve3d.h"
#include "og/geo3d/plane.h"
#include "og/geo3d/polar_developable.h"
#include "og/geo3d/polyhedron.h"
#include "og/geo3d/poly3d.h"
#include "og/geo3d/reg_dodecahedron.h"
#include "og/geo3d/reg_frustum.h"
#include "og/geo3d/rot_matrix.h"
#include "og/geo3d/str_l3d.h"
#include "og/geo3d/surf_of_revol.h"
#include "og/geo3d/surface_curve.h"
// surfaces: ruled surfaces, graphs, helical surfaces, quadrics, the classics
#include "og/surfaces/classic_ruled.h"
#include "og/surfaces/function_graph.h"
#include "og/surfaces/helical_surface.h"
#include "og/surfaces/helicoid_catenoid.h"
#include "og/surfaces/oloid.h"
#include "og/surfaces/quadric.h"
#include "og/surfaces/ruled_surface.h"
#include "og/surfaces/showpieces.h"
#include "og/surfaces/trochoidal_sea.h"
// solids: closed meshes with Boolean operations (CGAL inside the library only)
#include "og/solids/mesh_file.h"
#include "og/solids/solid.h"
#include "og/solids/solid_section.h"
#include "og/solids/triangle_mesh.h"
// splines: Bézier, rational Bézier, NUBS and NURBS in the plane and in space
#include "og/curves/b_spline_curve.h"
#include "og/curves/bezier_curve.h"
// free-form surfaces and sweeps: Bézier, rational Bézier, NUBS and NURBS surfaces, path surfaces, pipes
#include "og/freeform/b_spline_surface.h"
#include "og/freeform/bezier_surface.h"
#include "og/freeform/path_surface.h"
#include "og/freeform/tube_surface.h"
// kinematics
#include "og/kinematics/equiangular_spiral.h"
#include "og/kinematics/four_bar_linkage.h"
#include "og/kinematics/kinematic_map.h"
#include "og/kinematics/maltese_gear.h"
#include "og/kinematics/motion2d.h"
// descriptive geometry: hidden lines, Monge's method, axonometry, shadows
#include "og/descriptive/axonometry.h"
#include "og/descriptive/hidden_lines.h"
#include "og/descriptive/monge_sheet.h"
#include "og/descriptive/monge_view.h"
#include "og/descriptive/shadow.h"
// projective geometry: cross ratio, projectivities, Steiner's conics, collineations, reguli, polarity
#include "og/projective/collineation2d.h"
#include "og/projective/complete_quadrangle.h"
#include "og/projective/complete_quadrilateral.h"
#include "og/projective/cross_ratio.h"
#include "og/projective/desargues.h"
#include "og/projective/proj_scale2d.h"
#include "og/projective/proj_scale3d.h"
#include "og/projective/projectivity2d.h"
#include "og/projective/projectivity3d.h"
#include "og/projective/quadric_polarity.h"
#include "og/projective/regulus.h"
// fractals (escape-time and Newton kernels, og_fractals)
#include "og/fractals/escape_image.h"
#include "og/fractals/mandelbrot.h"
#include "og/fractals/newton_fractal.h"
#include "og/fractals/polynomial_roots.h"
// the lecture's drawing tools
#include "og/canvas/canvas.h"
#include "og/canvas/clip_segment.h"
#include "og/canvas/l_system.h"
#include "og/canvas/real_rect.h"
// scene functions
#include "og/app/handbook_functions.h"

using namespace og;  // NOLINT: the handbook's names are global
