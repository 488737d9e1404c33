#local R = ;
