# Grammar of the tower task (paper IV, Fig. 5), handgrid-grammar/1 (docs/recognition.md).
# Per hand: `actions` is the vocabulary the hand's composite HMM has one action HMM for, in
# this order; every chain in `ordered` may only be gone through in its order (entered at its
# first action, left after its last). Whole chains and the other actions follow each other in
# any order. The left hand never takes cubes, so it has no cube actions.
format: handgrid-grammar/1
hands:
  right:
    actions: [idle, reach_cube, grasp_cube, retract_cube, reach_bolt, grasp_bolt, retract_bolt,
              assemble]
    ordered:
      - [reach_cube, grasp_cube, retract_cube]
      - [reach_bolt, grasp_bolt, retract_bolt]
  left:
    actions: [idle, reach_bolt, grasp_bolt, retract_bolt, assemble]
    ordered:
      - [reach_bolt, grasp_bolt, retract_bolt]
