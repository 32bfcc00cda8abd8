#include <immintrin.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>
static inline void Cols(const double* base,const int* idx, __m512d& X, __m512d& Y, __m512d& Z){
    __m512d r01=_mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_load_pd(base+4*idx[0])),_mm256_load_pd(base+4*idx[4]),1);
    __m512d r23=_mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_load_pd(base+4*idx[1])),_mm256_load_pd(base+4*idx[5]),1);
    __m512d r45=_mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_load_pd(base+4*idx[2])),_mm256_load_pd(base+4*idx[6]),1);
    __m512d r67=_mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_load_pd(base+4*idx[3])),_mm256_load_pd(base+4*idx[7]),1);
    __m512d t0=_mm512_unpacklo_pd(r01,r23), t1=_mm512_unpackhi_pd(r01,r23), t2=_mm512_unpacklo_pd(r45,r67), t3=_mm512_unpackhi_pd(r45,r67);
    X=_mm512_shuffle_f64x2(t0,t2,0x88); Y=_mm512_shuffle_f64x2(t1,t3,0x88); Z=_mm512_shuffle_f64x2(t0,t2,0xdd);
}
int main(){
  const int N=4428, P=10000, REP=20000;
  std::vector<double> f[6]; for(auto&v:f)v.resize(N);
  double* vel=(double*)aligned_alloc(64,4*8*N); double* ang=(double*)aligned_alloc(64,4*8*N);
  for(int i=0;i<N;i++) for(int k=0;k<3;k++){f[k][i]=i*0.1*(k+1); f[k+3][i]=i*0.1*(k+4); vel[4*i+k]=f[k][i]; ang[4*i+k]=f[k+3][i];}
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
    __m512d c[12];
    Cols(vel,&a[p],c[0],c[1],c[2]); Cols(ang,&a[p],c[3],c[4],c[5]);
    Cols(vel,&b[p],c[6],c[7],c[8]); Cols(ang,&b[p],c[9],c[10],c[11]);
    for(int k=0;k<6;k++) acc2=_mm512_add_pd(acc2,_mm512_mul_pd(c[k+6],c[k]));
  }
  auto t2=std::chrono::steady_clock::now();
  double s1=std::chrono::duration<double>(t1-t0).count(), s2=std::chrono::duration<double>(t2-t1).count();
  printf("gather %.3f aos %.3f ratio %.2f (%g %g) ns/batch %.2f %.2f\n",s1,s2,s1/s2,_mm512_reduce_add_pd(acc),_mm512_reduce_add_pd(acc2),s1*1e9/(REP*P/8.),s2*1e9/(REP*P/8.));
}
