camera {
  perspective
  location <0, 1, -5>
  look_at <0, 0, 0>
  up y
  right 4/3*x
  direction z
  sky <0, 1, 0>
  angle 60
}
