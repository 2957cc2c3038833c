#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 ambient_light rgb <1, 1, 1> }
camera {
  perspective
  location <-1, -3.5, 3>
  sky <0, 0, 1>
  up <0, 0, 1>
  right <-image_width / image_height, 0, 0>
  angle 45
  look_at <5, 0, 1>
}
light_source { <1, -8, 10> color rgb <1, 1, 1> }
box { <6, -2, 0>, <7, -1, 2>
  pigment { color rgb <1, 0, 0> }
  finish { ambient 0.20000000000000001 diffuse 0.80000000000000004 specular 0 phong 0 }
}
box { <5, -0.5, 0>, <7, 0.5, 1>
  pigment { color rgb <0, 1, 0> }
  finish { ambient 0.20000000000000001 diffuse 0.80000000000000004 specular 0 phong 0 }
}
box { <4, 1, 0>, <7, 2, 0.5>
  pigment { color rgb <0, 0, 1> }
  finish { ambient 0.20000000000000001 diffuse 0.80000000000000004 specular 0 phong 0 }
}
plane { <0, 0, 1>, -0
  pigment { color rgb <1, 1, 1> }
  finish { ambient 0.20000000000000001 diffuse 0.80000000000000004 specular 0 phong 0 }
}
