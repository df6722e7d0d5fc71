<!-- bench_render's default scene: a palm, four three-link capsule fingers and a box, at the
     640x480 the offscreen buffer allows; the free camera angles match SceneRenderer's default -->
<mujoco model="bench_scene">
  <visual>
    <global offwidth="640" offheight="480" azimuth="180" elevation="-20"/>
  </visual>
  <default>
    <geom rgba="0.75 0.75 0.78 1"/>
    <joint type="hinge" axis="0 1 0" damping="0.1" range="-0.2 1.6" limited="true"/>
  </default>
  <worldbody>
    <light pos="0.5 0 1" dir="-0.5 0 -1" directional="true"/>
    <geom name="floor" type="plane" pos="0 0 -0.15" size="0.5 0.5 0.05" rgba="0.4 0.45 0.5 1"/>
    <geom name="palm" type="box" size="0.02 0.056 0.047"/>
    <body name="F" pos="0 0.0435 0.05">
      <joint/><geom type="capsule" fromto="0 0 0 0 0 0.054" size="0.012"/>
      <body pos="0 0 0.054"><joint/><geom type="capsule" fromto="0 0 0 0 0 0.038" size="0.012"/>
        <body pos="0 0 0.038"><joint/><geom type="capsule" fromto="0 0 0 0 0 0.027" size="0.012"
                                              rgba="0.9 0.5 0.1 1"/></body></body>
    </body>
    <body name="M" pos="0 0 0.05">
      <joint/><geom type="capsule" fromto="0 0 0 0 0 0.054" size="0.012"/>
      <body pos="0 0 0.054"><joint/><geom type="capsule" fromto="0 0 0 0 0 0.038" size="0.012"/>
        <body pos="0 0 0.038"><joint/><geom type="capsule" fromto="0 0 0 0 0 0.027" size="0.012"
                                              rgba="0.9 0.5 0.1 1"/></body></body>
    </body>
    <body name="R" pos="0 -0.0435 0.05">
      <joint/><geom type="capsule" fromto="0 0 0 0 0 0.054" size="0.012"/>
      <body pos="0 0 0.054"><joint/><geom type="capsule" fromto="0 0 0 0 0 0.038" size="0.012"/>
        <body pos="0 0 0.038"><joint/><geom type="capsule" fromto="0 0 0 0 0 0.027" size="0.012"
                                              rgba="0.9 0.5 0.1 1"/></body></body>
    </body>
    <body name="T" pos="0.03 0 -0.0" euler="0 0 0">
      <joint axis="0 0 1"/><geom type="capsule" fromto="0 0 0 0.04 0 0.02" size="0.012"/>
      <body pos="0.04 0 0.02"><joint/><geom type="capsule" fromto="0 0 0 0.01 0 0.04"
                                              size="0.012" rgba="0.9 0.5 0.1 1"/></body>
    </body>
    <body name="object" pos="0.06 0 0.12">
      <freejoint/>
      <geom type="box" size="0.025 0.025 0.025" rgba="0.2 0.5 0.9 1"/>
    </body>
  </worldbody>
</mujoco>
