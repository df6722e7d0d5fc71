# Paper Fig. 9, action primitive II: after the grasp, the ring finger becomes the exploration
# finger (hybrid control, 0.1 N) while T, F, M hold the sphere with planned forces, written as a
# structural task (CTask of PTasks with entry/output FIstates and transition conditions).
# Acceptance (ground truth): ring force RMS error <= 0.03 N around 0.1 N, no drop.
include: [../common/hand.yaml, local_controller.yaml]
name: fig9_ring_exploration
description: ring finger explores with 0.1 N while TFM hold the sphere
seed: 1
duration: 8.0
object:
  shape: sphere
  radius: 0.025
  mass: 0.05
  friction: [1.0, 0.0, 0.0001]
  position: [0.085, 0.0, 0.055]
  human: {holds: true, release_on_request: true, release_delay: 0.2}
controller:
  tasks:
    - {type: hold, duration: 0.5}
    - type: ctask
      name: R exploration
      fingers:
        R:
          - name: touch with the small force
            primitive: hybrid
            entry: {contact: true, role: grip}
            output: {contact: true, role: explore}
            force: 0.1
            until: time
            duration: 4.0
          - name: grip again
            primitive: composite
            entry: {contact: true, role: explore}
            until: force_settled
            duration: 2.0
        T: [{primitive: composite, until: time, duration: 4.0, manipulating: true}]
        F: [{primitive: composite, until: time, duration: 4.0, manipulating: true}]
        M: [{primitive: composite, until: time, duration: 4.0, manipulating: true}]
    - {type: hold, duration: 1.0}
