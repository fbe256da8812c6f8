schema: dyncontact.env/1
name: step_up
surfaces:
- id: start
  kind: ground
  vertices:
  - - -0.39999999999999997
    - -0.5
    - 0.0
  - - 0.8
    - -0.5
    - 0.0
  - - 0.8
    - 0.5
    - 0.0
  - - -0.39999999999999997
    - 0.5
    - 0.0
  normal:
  - 0.0
  - 0.0
  - 1.0
  mu: 0.5
- id: step
  kind: ground
  vertices:
  - - 0.85
    - -0.5
    - 0.12
  - - 1.65
    - -0.5
    - 0.12
  - - 1.65
    - 0.5
    - 0.12
  - - 0.85
    - 0.5
    - 0.12
  normal:
  - 0.0
  - 0.0
  - 1.0
  mu: 0.5
- id: ramp
  kind: ground
  vertices:
  - - 1.7022481256248883
    - -0.5
    - 0.07507496250892733
  - - 2.5977518743751116
    - -0.5
    - 0.16492503749107268
  - - 2.5977518743751116
    - 0.5
    - 0.16492503749107268
  - - 1.7022481256248883
    - 0.5
    - 0.07507496250892733
  normal:
  - -0.09983341664682817
  - 0.0
  - 0.9950041652780257
  mu: 0.5
start:
- effector: left_foot
  position:
  - 0.0
  - 0.1
  - 0.0
  rpy:
  - 0.0
  - 0.0
  - 0.0
  surface: start
  mu: 0.5
- effector: right_foot
  position:
  - 0.0
  - -0.1
  - 0.0
  rpy:
  - 0.0
  - 0.0
  - 0.0
  surface: start
  mu: 0.5
goal:
  center:
  - 2.2
  - 0.0
  radius: 0.3
meta:
  generator: 'hand-written example: flat start, a 12 cm step, a gentle ramp'
