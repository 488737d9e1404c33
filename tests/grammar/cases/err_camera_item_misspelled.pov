camera {
  locaton <0, 1, -5>
  look_at 0
}
