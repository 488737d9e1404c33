// A line comment at the start of the file.
sphere { 0, 1 } // after a statement
// sphere { 0, 2 } is commented out
box { 0, // inside a statement
      1 }
// A comment on the last line, without a newline after it.
// no newline at the end