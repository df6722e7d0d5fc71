include: ../common/hand.yaml
"object.mass": 1
