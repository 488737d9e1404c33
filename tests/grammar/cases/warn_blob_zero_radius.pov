#version 3.7;
// A component of radius 0 adds nothing (POV-Ray says nothing); a blob with no positive
// component is empty.
blob { threshold 0.5 sphere { 0, 0, 1 } sphere { x, 1, 1 } }
blob { sphere { 0, 1, -1 } }
