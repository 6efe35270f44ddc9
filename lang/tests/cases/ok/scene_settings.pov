// global_settings items, clamping and unsupported blocks, background kept as written.
#version 3.7;
global_settings {
  assumed_gamma 1.0
  max_trace_level 0
  adc_bailout 0.01
  ambient_light rgb <0.5,0.5,0.5>
  irid_wavelength <0.6,0.5,0.4>
  noise_generator 1
  number_of_waves 0
  radiosity { count 100 nearest_count 5 }
}
global_settings { assumed_gamma 2.2 max_trace_level 1000 }
background { rgbt <0.2,0.4,0.6,0.5> }
sphere { 0, 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb 1] [1 rgb <0,0,1>] } scale 2 } emission 0.5 rotate x*90 }
