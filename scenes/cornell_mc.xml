<?xml version="1.0"?>
<!-- The demo: a Cornell-like room of surfels (data/room.bde) with the Stanford bunny,
     its normals from bde-normals (out/bunny_normals.ply, made by ./setup.sh demo), in
     Monte Carlo global illumination: the emissive lamp patch is sampled directly
     (sample_emitters), so shadows are soft and the walls bleed colour; 32 paths per pixel,
     denoised (the edge-avoiding filter guided by the first hits' albedo, normal and
     depth), look as clean as several hundred. No point light: one so close to the
     ceiling would light it 400-fold and spray fireflies. -->
<scene>
  <camera p_x="0.5" p_y="0.5" p_z="2.35" d_x="0.5" d_y="0.5" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="37"/>
  <render width="320" height="320" illumination="montecarlo" samples="32" max_depth="4" sampler="qmc"
          AA="true" seed="1" sample_emitters="true" denoise="true" blend="true" output="../out/cornell_mc.png"/>
  <object path="../data/room.bde"/>
  <object path="../out/bunny_normals.ply">
    <transform translate="0.55 -0.1 0.45" rotate="0 0.4 0" scale="3 3 3"/>
    <material diffuse="0.85 0.85 0.85"/>
  </object>
</scene>
