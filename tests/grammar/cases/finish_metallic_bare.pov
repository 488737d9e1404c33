// `metallic` alone, with an amount, and last in the block.
sphere { 0, 1 finish { metallic phong 1 } }
sphere { 0, 1 finish { phong 1 metallic 0.5 } }
sphere { 0, 1 finish { metallic } }
