/* Comments nest: /* this inner comment */ does not end the outer one. */
sphere { 0, 1 }
/* /* /* three deep */ */ */ box { 0, 1 }
