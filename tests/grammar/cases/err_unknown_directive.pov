#includ "colors.inc"
