#version 3.7;
// height_field { function ... } waits for functions.
height_field { function 20, 20 { x * y } smooth }
