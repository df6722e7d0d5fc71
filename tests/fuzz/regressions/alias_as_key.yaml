name: &n x
*n : 1
