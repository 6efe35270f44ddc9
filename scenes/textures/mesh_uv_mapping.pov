// mesh_uv_mapping.pov -- uv_mapping on mesh2 and mesh: an image_map at the faces' uv
//
// Top: a folded mesh2 sheet with one uv vector per vertex (no uv_indices, so the face
// indices pick them), the picture stretched once across it. Bottom left: a mesh2 quad
// with its own uv list and uv_indices running u from 0 to 2, so the picture repeats
// twice. Bottom right: a mesh whose first triangle carries uv_vectors (the picture
// mirrored) and whose second has none: every point of it is at uv <0, 0>, one colour.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6.9282> look_at <0, 0, 0> angle 60 right x*4/3 }
light_source { <-5, 6, -10> color rgb 1 }
background { rgb <0.3, 0.35, 0.4> }

#declare Picture = texture {
  pigment { image_map { png "images/picture.png" interpolate 2 } }
  finish { ambient 0.3 diffuse 0.7 }
}

mesh2 {
  vertex_vectors { 6,
    <-3.8, 0.2, 0>, <0, 0.2, -1>, <3.8, 0.2, 0>,
    <-3.8, 2.8, 0>, <0, 2.8, -1>, <3.8, 2.8, 0> }
  uv_vectors { 6, <0, 0>, <0.5, 0>, <1, 0>, <0, 1>, <0.5, 1>, <1, 1> }
  face_indices { 4, <0, 1, 4>, <0, 4, 3>, <1, 2, 5>, <1, 5, 4> }
  uv_mapping
  texture { Picture }
}

mesh2 {
  vertex_vectors { 4, <-3.8, -2.8, 0>, <-0.2, -2.8, 0>, <-0.2, -0.2, 0>, <-3.8, -0.2, 0> }
  uv_vectors { 4, <0, 1>, <2, 1>, <2, 0>, <0, 0> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  uv_indices { 2, <3, 2, 1>, <3, 1, 0> }
  uv_mapping
  texture { Picture }
}

mesh {
  triangle { <0.2, -2.8, 0>, <3.8, -2.8, 0>, <0.2, -0.2, 0>
    uv_vectors <1, 0>, <0, 0>, <1, 1> }
  triangle { <3.8, -2.8, 0>, <3.8, -0.2, 0>, <0.2, -0.2, 0> }
  uv_mapping
  texture { Picture }
}
