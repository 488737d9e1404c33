// A later item of a kind overrides the earlier one.
sphere { 0, 1 finish { phong 0.2 phong 0.8 } }
