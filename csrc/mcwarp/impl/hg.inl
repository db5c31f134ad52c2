/* mcwarp/impl/hg.inl -- body of mcwarp/hg.h for one precision (see impl/prec_begin.h). */
