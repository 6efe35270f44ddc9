// Light types overwrite each other; cone parameters follow `spotlight`.
#version 3.7;
light_source { <0,10,0>, rgb <1,0.5,0.25> spotlight radius 10 falloff 15 tightness 2 point_at <0,0,1> }
light_source { <1,2,3>, 1 spotlight shadowless }
light_source { <1,2,3>, color rgbt <1,1,1,0.5> shadowless spotlight }
light_source { <0,5,0>, 1 cylinder radius 2 point_at 0 fade_distance 3 fade_power 2 }
light_source { 0, 1 parallel point_at -y translate <1,0,0> }
light_source { <0,3,0>, 1 area_light x*2, z*2, 3, 3 adaptive 1 jitter circular orient }
light_source { <0,4,0>, 1 looks_like { sphere { 0, 0.5 pigment { rgb 1 } } } }
#declare L = light_source { <1,1,1>, rgb 0.5 }
light_source { L translate y }
union { light_source { <0,0,0>, 1 } sphere { 0, 1 } translate x*5 }
