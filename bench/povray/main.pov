#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 ambient_light rgb <1, 1, 1> }
camera {
  perspective
  location <-10, 0, 2>
  sky <0, 0, 1>
  up <0, 0, 1>
  right <-image_width / image_height, 0, 0>
  angle 45
  look_at <0, 0, 1>
}
light_source { <0, 5, 10> color rgb <1, 1, 1> }
light_source { <-5, 10, 5> color rgb <1, 1, 1> }
sphere { <4, -2, 0>, 1
  pigment { color rgb <1, 0, 0> }
  finish { ambient 0.20000000000000001 diffuse 0.80000000000000004 specular 0 phong 0 }
}
sphere { <6, 2, 1>, 2
  pigment { color rgb <0.58039215686274515, 0, 0.82745098039215681> }
  finish { ambient 0.20000000000000001 diffuse 0.20000000000000001 specular 0 phong 0 reflection { 0.59999999999999998 metallic } }
}
box { <-0.5, -3, -1>, <0.5, -2, 0>
  pigment { color rgb <0, 0, 1> }
  finish { ambient 0.20000000000000001 diffuse 0.80000000000000004 specular 0 phong 0 }
}
plane { <0, 0, 1>, -1
  pigment { color rgb <0.69999999999999996, 0.69999999999999996, 0.69999999999999996> }
  finish { ambient 0.20000000000000001 diffuse 0.59999999999999998 specular 0 phong 0 reflection { 0.20000000000000001 metallic } }
}
