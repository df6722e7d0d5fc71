name: odd_video
outputs:
  width: 641
