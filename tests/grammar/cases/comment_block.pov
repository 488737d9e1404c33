/* A block comment
   over several lines:
   sphere { 0, 2 } */
sphere { /* inside */ 0, /**/ 1 }
/***/ box { 0, 1 } /* ** * / */
