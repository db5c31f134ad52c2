/* mcwarp/impl/vmf.inl -- body of mcwarp/vmf.h for one precision (see impl/prec_begin.h). */
