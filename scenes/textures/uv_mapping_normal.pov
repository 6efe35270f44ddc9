// uv_mapping_normal.pov -- uv_mapping inside normal and texture blocks
//
// Left: a sphere with normal { uv_mapping gradient x … }: ridges every tenth of the
// longitude, i.e. meridians, which a 3D gradient could not give. Middle: a torus with
// texture { uv_mapping pigment { checker … } normal { bumps … } finish { … } }: the whole
// texture, bumps included, laid out in (u, v) (rotated before the texture is given).
// Right: a sphere whose texture is a
// pigment_map entry that is uv-mapped, mixed by a 3D gradient with a plain one.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2, -7> look_at <0, 0.2, 0> angle 52 right x*4/3 }
light_source { <-5, 8, -10> color rgb 1 }
background { rgb <0.3, 0.35, 0.4> }

sphere { 0, 1
  pigment { rgb <0.9, 0.8, 0.6> }
  normal { uv_mapping gradient x 0.8 sine_wave scale 0.1 }
  finish { ambient 0.2 diffuse 0.8 phong 0.6 }
  rotate 20*x
  translate <-2.3, 0.3, 0>
}

torus { 0.8, 0.35
  rotate -55*x
  texture {
    uv_mapping
    pigment { checker rgb <0.9, 0.3, 0.2>, rgb <0.95, 0.9, 0.8> scale <1/12, 1/4, 1> }
    normal { bumps 0.6 scale 0.03 }
    finish { ambient 0.2 diffuse 0.8 specular 0.4 }
  }
  translate <0, 0.3, 0>
}

sphere { 0, 1
  pigment {
    gradient y
    pigment_map {
      [0.3 uv_mapping checker rgb <0.1, 0.3, 0.8>, rgb 1 scale <1/10, 1/5, 1>]
      [0.7 rgb <0.2, 0.7, 0.3>]
    }
    scale 2 translate -y
  }
  finish { ambient 0.3 diffuse 0.7 }
  translate <2.3, 0.3, 0>
}
