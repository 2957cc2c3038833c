#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 ambient_light rgb <1, 1, 1> }
camera {
  perspective
  location <-7.5, -4.2999999999999998, 3>
  sky <0, 0, 1>
  up <0, 0, 1>
  right <-image_width / image_height, 0, 0>
  angle 45
  look_at <0, 0, 1>
}
light_source { <0, 0, 10> color rgb <1, 1, 1> }
box { <5, 5, -1>, <6, 6, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <5, 4, -1>, <6, 5, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <5, 3, -1>, <6, 4, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <5, 2, -1>, <6, 3, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <5, 1, -1>, <6, 2, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <5, 0, -1>, <6, 1, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <5, -1, -1>, <6, 0, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <5, -2, -1>, <6, -1, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <5, -3, -1>, <6, -2, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <5, -4, -1>, <6, -3, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <4, 5, -1>, <5, 6, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <4, 4, -1>, <5, 5, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <4, 3, -1>, <5, 4, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <4, 2, -1>, <5, 3, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <4, 1, -1>, <5, 2, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <4, 0, -1>, <5, 1, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <4, -1, -1>, <5, 0, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <4, -2, -1>, <5, -1, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <4, -3, -1>, <5, -2, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <4, -4, -1>, <5, -3, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <3, 5, -1>, <4, 6, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <3, 4, -1>, <4, 5, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <3, 3, -1>, <4, 4, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <3, 2, -1>, <4, 3, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <3, 1, -1>, <4, 2, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <3, 0, -1>, <4, 1, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <3, -1, -1>, <4, 0, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <3, -2, -1>, <4, -1, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <3, -3, -1>, <4, -2, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <3, -4, -1>, <4, -3, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <2, 5, -1>, <3, 6, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <2, 4, -1>, <3, 5, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <2, 3, -1>, <3, 4, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <2, 2, -1>, <3, 3, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <2, 1, -1>, <3, 2, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <2, 0, -1>, <3, 1, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <2, -1, -1>, <3, 0, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <2, -2, -1>, <3, -1, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <2, -3, -1>, <3, -2, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <2, -4, -1>, <3, -3, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <1, 5, -1>, <2, 6, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <1, 4, -1>, <2, 5, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <1, 3, -1>, <2, 4, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <1, 2, -1>, <2, 3, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <1, 1, -1>, <2, 2, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <1, 0, -1>, <2, 1, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <1, -1, -1>, <2, 0, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <1, -2, -1>, <2, -1, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <1, -3, -1>, <2, -2, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <1, -4, -1>, <2, -3, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <0, 5, -1>, <1, 6, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <0, 4, -1>, <1, 5, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <0, 3, -1>, <1, 4, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <0, 2, -1>, <1, 3, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <0, 1, -1>, <1, 2, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <0, 0, -1>, <1, 1, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <0, -1, -1>, <1, 0, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <0, -2, -1>, <1, -1, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <0, -3, -1>, <1, -2, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <0, -4, -1>, <1, -3, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-1, 5, -1>, <0, 6, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-1, 4, -1>, <0, 5, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-1, 3, -1>, <0, 4, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-1, 2, -1>, <0, 3, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-1, 1, -1>, <0, 2, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-1, 0, -1>, <0, 1, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-1, -1, -1>, <0, 0, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-1, -2, -1>, <0, -1, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-1, -3, -1>, <0, -2, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-1, -4, -1>, <0, -3, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-2, 5, -1>, <-1, 6, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-2, 4, -1>, <-1, 5, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-2, 3, -1>, <-1, 4, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-2, 2, -1>, <-1, 3, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-2, 1, -1>, <-1, 2, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-2, 0, -1>, <-1, 1, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-2, -1, -1>, <-1, 0, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-2, -2, -1>, <-1, -1, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-2, -3, -1>, <-1, -2, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-2, -4, -1>, <-1, -3, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-3, 5, -1>, <-2, 6, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-3, 4, -1>, <-2, 5, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-3, 3, -1>, <-2, 4, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-3, 2, -1>, <-2, 3, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-3, 1, -1>, <-2, 2, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-3, 0, -1>, <-2, 1, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-3, -1, -1>, <-2, 0, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-3, -2, -1>, <-2, -1, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-3, -3, -1>, <-2, -2, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-3, -4, -1>, <-2, -3, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-4, 5, -1>, <-3, 6, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-4, 4, -1>, <-3, 5, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-4, 3, -1>, <-3, 4, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-4, 2, -1>, <-3, 3, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-4, 1, -1>, <-3, 2, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-4, 0, -1>, <-3, 1, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-4, -1, -1>, <-3, 0, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-4, -2, -1>, <-3, -1, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-4, -3, -1>, <-3, -2, 0>
  pigment { color rgb <1, 1, 1> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
box { <-4, -4, -1>, <-3, -3, 0>
  pigment { color rgb <0, 0, 0> }
  finish { ambient 1 diffuse 0 specular 0 phong 0 }
}
plane { <-1, 0, 0>, -6
  pigment { color rgb <0.80000000000000004, 0.80000000000000004, 0.80000000000000004> }
  finish { ambient 0.20000000000000001 diffuse 0.80000000000000004 specular 0 phong 0 }
}
plane { <0, -1, 0>, -6
  pigment { color rgb <0.80000000000000004, 0.80000000000000004, 0.80000000000000004> }
  finish { ambient 0.20000000000000001 diffuse 0.80000000000000004 specular 0 phong 0 }
}
plane { <1, 0, 0>, -5
  pigment { color rgb <0.80000000000000004, 0.80000000000000004, 0.80000000000000004> }
  finish { ambient 0.20000000000000001 diffuse 0.80000000000000004 specular 0 phong 0 }
  no_image
}
plane { <0, 1, 0>, -5
  pigment { color rgb <0.80000000000000004, 0.80000000000000004, 0.80000000000000004> }
  finish { ambient 0.20000000000000001 diffuse 0.80000000000000004 specular 0 phong 0 }
}
plane { <0, 0, -1>, -12
  pigment { color rgb <0.80000000000000004, 0.80000000000000004, 0.80000000000000004> }
  finish { ambient 0.20000000000000001 diffuse 0.80000000000000004 specular 0 phong 0 }
}
sphere { <0, 2, 1>, 1
  pigment { color rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0 specular 0 phong 0 reflection { 1 metallic } }
}
sphere { <0, -2, 1>, 1
  pigment { color rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0 specular 0 phong 0 reflection { 1 metallic } }
}
