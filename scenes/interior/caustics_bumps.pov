// caustics_bumps.pov -- fake caustics follow a surface's normal pattern
//
// A transparent sheet with `caustics` brightens the shadow light by 1 + |n·d|^(45c),
// where n is the sheet's normal at the point the shadow ray crosses it: with a `normal`
// pattern that is the perturbed normal, so bumpy water throws a rippled light pattern
// on the floor below (as in POV-Ray's interior/caustic2.pov). Left: bumps; right:
// waves, scaled; both seen under a sheet that is itself out of view.

#version 3.7;
global_settings { assumed_gamma 1 }

camera { location <0, 5, -9> look_at <0, 0, 0> angle 60 right x*image_width/image_height }
light_source { <0, 50, 0> color rgb 1 }

plane { y, 0 pigment { rgb 0.6 } finish { ambient 0.1 diffuse 0.7 } }

#declare Water = material {
  texture { pigment { rgbf <0.7, 0.7, 1, 0.9> } }
  interior { ior 1.1 caustics 1 }
}
box { <-8, 7, -4>, <0, 7.1, 12> material { Water } normal { bumps 0.5 } hollow }
box { <0, 7, -4>, <8, 7.1, 12> material { Water } normal { waves 0.6 scale 0.7 } hollow }
