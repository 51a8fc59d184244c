<?xml version="1.0"?>
<!-- The same room and bunny with hard shadows: direct light of the point light under
     the lamp, Phong shading, a little ambient, and the lamp's own emission. -->
<scene>
  <camera p_x="0.5" p_y="0.5" p_z="2.35" d_x="0.5" d_y="0.5" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="37"/>
  <render width="320" height="320" illumination="hard" AA="true" blend="true" ambient="0.15 0.15 0.15"
          output="../out/cornell_hard.png"/>
  <object path="../data/room.bde"/>
  <object path="../out/bunny_normals.ply">
    <transform translate="0.55 -0.1 0.45" rotate="0 0.4 0" scale="3 3 3"/>
    <material ambient="0.85 0.85 0.85" diffuse="0.85 0.85 0.85" specular="0.2 0.2 0.2" phong="30"/>
  </object>
  <light position="0.5 0.95 0.5" intensity="1.2 1.2 1.2"/>
</scene>
