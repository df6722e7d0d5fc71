include: ../../../scenarios/paper/hold_sphere.yaml
name: camera_injection
cameras:
  - name: 'front" pos="0 0 0"/><geom name="injected" type="sphere" size="1"/><camera name="x'
    position: [0.3, 0.2, 0.2]
outputs:
  camera: 'front" pos="0 0 0"/><geom name="injected" type="sphere" size="1"/><camera name="x'
