// triangles.pov -- flat and smooth triangles
//
// Triangles are the building block of meshes.  `triangle { a, b, c }` is a
// flat piece: one normal for the whole face, so it is shaded uniformly.
// `smooth_triangle { a, na, b, nb, c, nc }` gives a normal at each corner,
// and the ray tracer blends them across the face (Phong normal
// interpolation).  The shape is still flat -- its outline and shadow are
// straight-edged -- but the shading and the highlight vary as if the surface
// were curved.  Left: a flat triangle.  Right: the same triangle with
// smooth normals that lean outwards.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2, -6> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <-2, 6, -6> color rgb 1 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }

triangle { <-3, 0.2, 0>, <-0.5, 0.2, 0.5>, <-1.6, 2.2, 0> pigment { color rgb <0.9, 0.6, 0.2> } finish { phong 0.8 } }
smooth_triangle {
  <0.5, 0.2, 0.5>, <-0.6, -0.3, -1>
  <3, 0.2, 0>, <0.6, -0.3, -1>
  <1.6, 2.2, 0>, <0, 0.8, -1>
  pigment { color rgb <0.9, 0.6, 0.2> } finish { phong 0.8 }
}
