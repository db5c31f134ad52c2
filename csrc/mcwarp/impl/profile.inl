/* mcwarp/impl/profile.inl -- body of mcwarp/profile.h for one precision (see impl/prec_begin.h). */
