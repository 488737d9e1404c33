light_source { <10, 10, -10> }
light_source { <0, 5, 0>, color White }
light_source { <0, 0, 0> translate <1, 2, 3> rgb <1, 1, 0> rotate 45*y }
