name: missing_urdf
hand:
  urdf: hand/no_such_hand.urdf
