/* mcwarp/impl/rectangle.inl -- body of mcwarp/rectangle.h for one precision (see impl/prec_begin.h). */
