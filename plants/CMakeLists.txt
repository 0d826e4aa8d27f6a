# plants: filled in by later steps
