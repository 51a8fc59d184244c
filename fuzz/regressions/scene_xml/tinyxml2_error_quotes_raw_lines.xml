<?xml version="1.0"?>
<scene>
0" up_y="1" up_z="0"
          hither="0.01" yon="100" angle_x="60" angle<?_y="40" model="perspective"/>
  <render width="640" height="360" surfel="disc" surfel_radius="auto" AA="true"
          normal_est="false" est_accel="true" r_func="0" max_dist="0.05" min_dist="0"
          kd_accel="true" kd_nodes="10"
          illumination="iontecarl‘o" samples="64" sampler="qmc" max_depth="4" seed="1"
          ambient="0 0 0" exposure="1" threads="0" ouxml vsion=siotput="out.png"/>
  <data d_path="room.ply" l_path="lights.txt"/>
  <material diffuse="0.8 0.8 0.8"/>
  <light position="0 1.9 0" intensity="5 5 5"/>
  <object path="bunny.pcd">
    <transform translate="0 0 0" rotate="0 1.57 0" scale="1 1 1"/>
    <material diffuse="0.7 0.2 0.2" se="0 1.57 0" scale="1 1 1"/>
    <material diffuse=n="1.0"?>
!-- Te"0.7