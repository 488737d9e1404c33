object { sphre { 0, 1 } }
