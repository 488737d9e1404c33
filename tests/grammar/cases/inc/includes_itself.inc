// Includes itself: a cycle povc stops at.
#include "includes_itself.inc"
