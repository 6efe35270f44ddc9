// uv_mapping_pigment.pov -- uv_mapping inside a pigment block: the pattern, with its own
// transforms, is looked up at the hit's surface point (u, v, 0)
//
// Left: a sphere whose pigment { uv_mapping checker … scale } tiles longitude and
// latitude; the object is rotated afterwards, and the checks turn with it because they
// live in (u, v). Middle: a torus with a uv-mapped spiral2 colour map. Right: a box
// whose gradient runs across its cube-map cross. Floor: a plane has no surface
// coordinates, so POV-Ray uses the world point's (x, y): the checker is constant along
// z and varies only with x (y is 0 on the floor).

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 0.3, 0> angle 55 right x*4/3 }
light_source { <-5, 8, -10> color rgb 1 }
background { rgb <0.3, 0.35, 0.4> }

sphere { 0, 1
  pigment { uv_mapping checker rgb <1, 0.9, 0.2>, rgb <0.1, 0.2, 0.7> scale <1/8, 1/4, 1> }
  finish { ambient 0.3 diffuse 0.7 }
  rotate <20, 30, 0>
  translate <-2.3, 0.6, 0>
}

torus { 0.8, 0.3
  pigment {
    uv_mapping spiral2 8
    color_map { [0 rgb <0.9, 0.2, 0.1>] [0.5 rgb <1, 1, 0.9>] [1 rgb <0.1, 0.5, 0.2>] }
    scale 0.2 translate <0.5, 0.5, 0>
  }
  finish { ambient 0.3 diffuse 0.7 }
  rotate -60*x
  translate <0, 0.6, 0>
}

box { -0.7, 0.7
  pigment { uv_mapping gradient x color_map { [0 rgb <0.2, 0.2, 1>] [1 rgb <1, 0.5, 0>] } frequency 4 }
  finish { ambient 0.3 diffuse 0.7 }
  rotate <-25, 35, 0>
  translate <2.3, 0.6, 0>
}

plane { y, -0.6
  pigment { uv_mapping checker rgb 0.9, rgb 0.4 scale 0.5 }
  finish { ambient 0.3 diffuse 0.7 }
}
