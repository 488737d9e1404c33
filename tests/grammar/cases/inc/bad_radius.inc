// An error in an include file: reported there, with the line that included it as a note.
sphere { 0, -1 }
