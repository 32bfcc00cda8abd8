#include <immintrin.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>
static inline void T8(const __m512d* r, __m512d* c){
  __m512d t[8],u[8];
  for(int k=0;k<4;k++){t[2*k]=_mm512_unpacklo_pd(r[2*k],r[2*k+1]); t[2*k+1]=_mm512_unpackhi_pd(r[2*k],r[2*k+1]);}
  // t0: a0 b0 a2 b2 a4 b4 a6 b6 ; t1: a1 b1 a3 b3 ...
  const __m512i i0=_mm512_set_epi64(13,12,5,4,9,8,1,0), i1=_mm512_set_epi64(15,14,7,6,11,10,3,2);
  u[0]=_mm512_permutex2var_pd(t[0],i0,t[2]); u[1]=_mm512_permutex2var_pd(t[1],i0,t[3]);
  u[2]=_mm512_permutex2var_pd(t[0],i1,t[2]); u[3]=_mm512_permutex2var_pd(t[1],i1,t[3]);
  u[4]=_mm512_permutex2var_pd(t[4],i0,t[6]); u[5]=_mm512_permutex2var_pd(t[5],i0,t[7]);
  u[6]=_mm512_permutex2var_pd(t[4],i1,t[6]); u[7]=_mm512_permutex2var_pd(t[5],i1,t[7]);
  for(int k=0;k<4;k++){c[k]=_mm512_shuffle_f64x2(u[k],u[k+4],0x44); c[k+4]=_mm512_shuffle_f64x2(u[k],u[k+4],0xee);}
}
int main(){
  const int N=4428, P=10000, REP=20000;
  std::vector<double> f[6]; for(auto&v:f)v.resize(N);
  double* aos=(double*)aligned_alloc(64,8*8*N);
  for(int i=0;i<N;i++) for(int k=0;k<6;k++){f[k][i]=i*0.1*(k+1); aos[8*i+k]=f[k][i];} 
  std::vector<int> a(P),b(P); for(int p=0;p<P;p++){a[p]=(p/4)%N; b[p]=(a[p]+1+rand()%60)%N;}
  __m512d acc=_mm512_setzero_pd();
  auto t0=std::chrono::steady_clock::now();
  for(int rep=0;rep<REP;rep++) for(int p=0;p<P;p+=8){
    __m256i ia=_mm256_loadu_si256((__m256i*)&a[p]), ib=_mm256_loadu_si256((__m256i*)&b[p]);
    for(int k=0;k<6;k++) acc=_mm512_add_pd(acc,_mm512_mul_pd(_mm512_i32gather_pd(ib,f[k].data(),8),_mm512_i32gather_pd(ia,f[k].data(),8)));
  }
  auto t1=std::chrono::steady_clock::now();
  __m512d acc2=_mm512_setzero_pd();
  for(int rep=0;rep<REP;rep++) for(int p=0;p<P;p+=8){
    __m512d ra[8],rb[8],ca[8],cb[8];
    for(int k=0;k<8;k++){ra[k]=_mm512_load_pd(aos+8*a[p+k]); rb[k]=_mm512_load_pd(aos+8*b[p+k]);}
    T8(ra,ca);T8(rb,cb);
    for(int k=0;k<6;k++) acc2=_mm512_add_pd(acc2,_mm512_mul_pd(cb[k],ca[k]));
  }
  auto t2=std::chrono::steady_clock::now();
  double s1=std::chrono::duration<double>(t1-t0).count(), s2=std::chrono::duration<double>(t2-t1).count();
  printf("gather %.3f aos %.3f ratio %.2f (%g %g) ns/batch %.2f %.2f\n",s1,s2,s1/s2,_mm512_reduce_add_pd(acc),_mm512_reduce_add_pd(acc2),s1*1e9/(REP*P/8.),s2*1e9/(REP*P/8.));
}
