#declare A = foo(1, 2);
