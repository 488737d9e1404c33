sphere { 0, 1 }
/* this comment
   is never closed
box { 0, 1 }
