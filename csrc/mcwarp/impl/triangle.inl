/* mcwarp/impl/triangle.inl -- body of mcwarp/triangle.h for one precision (see impl/prec_begin.h). */
